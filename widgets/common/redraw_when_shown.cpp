#include "common/redraw_when_shown.h"

#include <QEvent>
#include <QWidget>

namespace compensim::widgets {

RedrawWhenShown::RedrawWhenShown(QWidget* panel, std::function<void()> redraw)
    : QObject(panel), panel_(panel), redraw_(std::move(redraw)) {
  panel_->installEventFilter(this);
}

void RedrawWhenShown::request() {
  // isVisibleTo(window): a tab page is hidden while another tab is current, even in a window
  // not shown yet (tests, start-up), where isVisible() would be false for every page.
  if (panel_->isVisibleTo(panel_->window())) {
    pending_ = false;
    redraw_();
  } else {
    pending_ = true;
  }
}

bool RedrawWhenShown::eventFilter(QObject* watched, QEvent* event) {
  // ShowToParent comes whenever the tab widget shows the page, also in a window not yet shown;
  // Show when the page (or its window) appears on screen.
  if (watched == panel_ && pending_ &&
      (event->type() == QEvent::ShowToParent || event->type() == QEvent::Show)) {
    pending_ = false;
    redraw_();
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace compensim::widgets
