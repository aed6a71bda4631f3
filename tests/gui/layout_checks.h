// What a layout test asks of the window in any language and at any size: no text is cut, and
// nothing in the scenario column stands outside it (docs/gui.md, "Layout").
#pragma once

#include <algorithm>

#include <QAbstractButton>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStringList>
#include <QStyle>
#include <QTabBar>
#include <utility>
#include <vector>

#include "common/column_scroll_area.h"
#include "gui/main_window.h"
#include "scenario/scenario_panels.h"

namespace compensim::gui::testing {

/// The widgets whose text does not fit, each as "class 'name' text: width < needed", and the
/// tabs whose titles the tab bar does not show whole; none inside `except` (a panel another test
/// covers).
inline QStringList cut_widgets(MainWindow& w, const QWidget* except = nullptr) {
  QStringList cut;
  for (QWidget* widget : w.findChildren<QWidget*>()) {
    if (!widget->isVisibleTo(&w) || widget->width() <= 0) continue;
    if (except && except->isAncestorOf(widget)) continue;
    if (const auto* bar = qobject_cast<QTabBar*>(widget)) {
      for (int i = 0; i < bar->count(); ++i)
        if (!bar->rect().contains(bar->tabRect(i)))
          cut << QStringLiteral("the tab '%1'").arg(bar->tabText(i));
      continue;
    }
    const auto* label = qobject_cast<QLabel*>(widget);
    const auto* button = qobject_cast<QAbstractButton*>(widget);
    const auto* combo = qobject_cast<QComboBox*>(widget);
    if (!label && !button && !combo) continue;
    if (label && (label->wordWrap() || label->text().isEmpty())) continue;
    if (button && button->text().isEmpty()) continue;  // an icon's (a dock's float and close)
    // A combo box needs its current text's width and its arrow, at most its size hint (that
    // of its longest item, by Qt's own measure); a label or a button its size hint.
    const int needed = combo ? std::min(widget->fontMetrics().horizontalAdvance(combo->currentText()) + 24,
                                        widget->sizeHint().width())
                             : widget->sizeHint().width();
    if (widget->width() < needed)
      cut << QStringLiteral("%1 '%2' %3: %4 < %5")
                 .arg(QString::fromLatin1(widget->metaObject()->className()), widget->objectName(),
                      label    ? label->text()
                      : button ? button->text()
                               : combo->currentText())
                 .arg(widget->width())
                 .arg(needed);
  }
  return cut;
}

/// The scenario column's labels, fields, units and buttons that are not wholly inside its
/// viewport from left to right (they would need the side-scrolling the column does not have), or
/// that a panel around them cuts off; a label that wraps, also when it has fewer lines' height
/// than its text needs at its width.
inline QStringList outside_the_column(MainWindow& w) {
  QStringList cut;
  QWidget* viewport = w.scenarioColumn()->viewport();
  for (QWidget* widget : w.scenarioColumn()->widget()->findChildren<QWidget*>()) {
    const auto* label = qobject_cast<QLabel*>(widget);
    if (!widget->isVisibleTo(&w) || widget->width() <= 0) continue;
    if (!label && !qobject_cast<QLineEdit*>(widget) && !qobject_cast<QComboBox*>(widget) &&
        !qobject_cast<QAbstractButton*>(widget))
      continue;
    const int left = widget->mapTo(viewport, QPoint(0, 0)).x(), right = left + widget->width();
    int shown_left = std::max(left, 0), shown_right = std::min(right, viewport->width());
    for (QWidget* around = widget->parentWidget(); around && around != viewport;
         around = around->parentWidget()) {
      const int around_left = around->mapTo(viewport, QPoint(0, 0)).x();
      shown_left = std::max(shown_left, around_left);
      shown_right = std::min(shown_right, around_left + around->width());
    }
    const QString name = label ? label->text() : widget->objectName();
    if (shown_left > left || shown_right < right)
      cut << QStringLiteral("%1 '%2': %3..%4 shown of %5..%6 in a %7-px column")
                 .arg(QString::fromLatin1(widget->metaObject()->className()), name)
                 .arg(shown_left)
                 .arg(shown_right)
                 .arg(left)
                 .arg(right)
                 .arg(viewport->width());
    else if (label && label->wordWrap() && widget->height() < label->heightForWidth(widget->width()))
      cut << QStringLiteral("'%1': %2 px high of %3")
                 .arg(name)
                 .arg(widget->height())
                 .arg(label->heightForWidth(widget->width()));
  }
  return cut;
}

/// The scenario sections whose visible rows stand further apart than the form's vertical
/// spacing (a hidden row that still holds its place), each as "section: gap px after y of
/// spacing px"; the rows' labels and fields as they stand on screen, a label beside its field
/// and a label over it alike.
inline QStringList row_gaps(MainWindow& w) {
  QStringList gaps;
  for (QFormLayout* form : w.scenarioColumn()->widget()->findChildren<QFormLayout*>()) {
    QWidget* body = form->parentWidget();
    if (!body || !body->isVisibleTo(&w)) continue;
    const auto* section = qobject_cast<const widgets::ScenarioPanel*>(body->parentWidget());
    int spacing = form->verticalSpacing();
    if (spacing < 0) spacing = body->style()->pixelMetric(QStyle::PM_LayoutVerticalSpacing);
    std::vector<std::pair<int, int>> spans;  // top, bottom of each visible label and field
    for (QWidget* widget : body->findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
      if (widget->isVisibleTo(&w) && form->indexOf(widget) >= 0)
        spans.emplace_back(widget->y(), widget->y() + widget->height());
    std::sort(spans.begin(), spans.end());
    int bottom = spans.empty() ? 0 : spans.front().second;
    for (const auto& [top, end] : spans) {
      if (top - bottom > spacing)
        gaps << QStringLiteral("%1: %2 px after y %3 of spacing %4")
                    .arg(section ? section->sectionTitle() : QString())
                    .arg(top - bottom)
                    .arg(bottom)
                    .arg(spacing);
      bottom = std::max(bottom, end);
    }
    // Hidden rows at the end would leave their band under the last visible one.
    const int end_gap = body->height() - form->contentsMargins().bottom() - bottom;
    if (!spans.empty() && end_gap > spacing)
      gaps << QStringLiteral("%1: %2 px under the last row of spacing %3")
                  .arg(section ? section->sectionTitle() : QString())
                  .arg(end_gap)
                  .arg(spacing);
  }
  return gaps;
}

}  // namespace compensim::gui::testing
