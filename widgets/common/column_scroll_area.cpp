#include "common/column_scroll_area.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QScrollBar>

namespace compensim::widgets {

ColumnScrollArea::ColumnScrollArea(QWidget* column, QWidget* parent) : QScrollArea(parent) {
  setWidget(column);
  setWidgetResizable(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  column->installEventFilter(this);
  guardWheels();
  fitWidth();
}

void ColumnScrollArea::guardWheels() {
  for (QWidget* field : widget()->findChildren<QWidget*>())
    if (qobject_cast<QComboBox*>(field) || qobject_cast<QAbstractSpinBox*>(field)) {
      field->setFocusPolicy(Qt::StrongFocus);  // no focus from the wheel itself
      field->installEventFilter(this);         // installed once, however often this runs
    }
}

bool ColumnScrollArea::eventFilter(QObject* watched, QEvent* event) {
  // A layout inside the column changed (new text, a row shown): its minimum width may have too.
  if (watched == widget() && event->type() == QEvent::LayoutRequest) {
    guardWheels();  // rows added since, too
    fitWidth();
  }
  // A wheel over a field without focus scrolls the column instead of changing the value.
  // (The area watches its scroll bars too: only the fields are meant here.)
  if (event->type() == QEvent::Wheel &&
      (qobject_cast<QComboBox*>(watched) || qobject_cast<QAbstractSpinBox*>(watched))) {
    auto* field = static_cast<QWidget*>(watched);
    if (!field->hasFocus()) {
      QCoreApplication::sendEvent(verticalScrollBar(), event);
      return true;
    }
  }
  return QScrollArea::eventFilter(watched, event);
}

void ColumnScrollArea::fitWidth() {
  // The vertical scroll bar is counted always: the width does not jump when it appears.
  setMinimumWidth(widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() +
                  2 * frameWidth());
}

}  // namespace compensim::widgets
