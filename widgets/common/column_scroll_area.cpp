#include "common/column_scroll_area.h"

#include <QEvent>
#include <QScrollBar>

namespace compensim::widgets {

ColumnScrollArea::ColumnScrollArea(QWidget* column, QWidget* parent) : QScrollArea(parent) {
  setWidget(column);
  setWidgetResizable(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  column->installEventFilter(this);
  fitWidth();
}

bool ColumnScrollArea::eventFilter(QObject* watched, QEvent* event) {
  // A layout inside the column changed (new text, a row shown): its minimum width may have too.
  if (watched == widget() && event->type() == QEvent::LayoutRequest) fitWidth();
  return QScrollArea::eventFilter(watched, event);
}

QSize ColumnScrollArea::sizeHint() const {
  return {minimumWidth(), QScrollArea::sizeHint().height()};
}

void ColumnScrollArea::fitWidth() {
  // The vertical scroll bar is counted always: the width does not jump when it appears.
  setMinimumWidth(widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() +
                  2 * frameWidth());
}

}  // namespace compensim::widgets
