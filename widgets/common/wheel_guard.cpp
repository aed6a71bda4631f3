#include "common/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QScrollBar>

namespace compensim::widgets {
namespace {

bool is_guarded(QObject* object) {
  return qobject_cast<QComboBox*>(object) || qobject_cast<QAbstractSpinBox*>(object);
}

/// The scroll area the field sits in (not a view inside the field), or null.
QAbstractScrollArea* enclosing_scroll_area(QWidget* field) {
  for (QWidget* w = field->parentWidget(); w; w = w->parentWidget())
    if (auto* area = qobject_cast<QAbstractScrollArea*>(w)) return area;
  return nullptr;
}

}  // namespace

void WheelGuard::install(QCoreApplication* app) {
  if (!app || app->findChild<WheelGuard*>(QString(), Qt::FindDirectChildrenOnly)) return;
  app->installEventFilter(new WheelGuard(app));
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
  // Qt gives a field with the wheel focus policy the focus before any filter sees the wheel:
  // each field is made to take it from a click or Tab only, as it is polished, before it shows.
  if (event->type() == QEvent::Polish && is_guarded(watched)) {
    auto* field = static_cast<QWidget*>(watched);
    if (field->focusPolicy() == Qt::WheelFocus) field->setFocusPolicy(Qt::StrongFocus);
  }
  if (event->type() != QEvent::Wheel || !is_guarded(watched)) return false;
  auto* field = static_cast<QWidget*>(watched);
  if (field->hasFocus()) return false;
  if (QAbstractScrollArea* area = enclosing_scroll_area(field))
    QCoreApplication::sendEvent(area->verticalScrollBar(), event);
  return true;
}

}  // namespace compensim::widgets
