// A Start button and its Cancel button trade places while work runs (docs/gui.md, "Keyboard").
// Qt hands the focus of a button it disables to the next field in the tab order: a Run button
// disabled under the user's click would give it to the combo box beside it, which then takes
// the wheel and the arrow keys though the user never chose it. So the focus goes to the
// partner button instead, the one that is enabled.
#pragma once

#include <QAbstractButton>
#include <initializer_list>
#include <utility>

namespace compensim::widgets {

/// `starts`: each button that starts work, with whether it is to be enabled.
inline void set_start_and_cancel_enabled(std::initializer_list<std::pair<QAbstractButton*, bool>> starts,
                                         QAbstractButton* cancel, bool cancel_enabled) {
  // The buttons turning on first, so that one of them can take the focus of one turning off.
  QAbstractButton* first_start = nullptr;
  bool focus_leaves_a_start = false;
  for (const auto& [button, enabled] : starts) {
    if (enabled) button->setEnabled(true);
    if (enabled && !first_start) first_start = button;
    if (!enabled && button->hasFocus()) focus_leaves_a_start = true;
  }
  if (cancel_enabled) cancel->setEnabled(true);
  if (cancel_enabled && focus_leaves_a_start) cancel->setFocus(Qt::OtherFocusReason);
  if (!cancel_enabled && first_start && cancel->hasFocus()) first_start->setFocus(Qt::OtherFocusReason);
  for (const auto& [button, enabled] : starts) button->setEnabled(enabled);
  cancel->setEnabled(cancel_enabled);
}

inline void set_start_and_cancel_enabled(QAbstractButton* start, bool start_enabled, QAbstractButton* cancel,
                                         bool cancel_enabled) {
  set_start_and_cancel_enabled({{start, start_enabled}}, cancel, cancel_enabled);
}

}  // namespace compensim::widgets
