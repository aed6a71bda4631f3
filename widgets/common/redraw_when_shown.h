// Redraws a panel when it can be seen. A hidden tab page would redraw for nothing — a surface
// render costs tens of ms with software OpenGL, a plot replot about ten — so a request while it
// is hidden is kept and carried out when its tab is shown.
#pragma once

#include <functional>

#include <QObject>

class QWidget;

namespace compensim::widgets {

class RedrawWhenShown : public QObject {
 public:
  RedrawWhenShown(QWidget* panel, std::function<void()> redraw);
  /// Redraws now if the panel is shown within its window (the window itself may not be shown
  /// yet), else the next time it is.
  void request();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QWidget* panel_;
  std::function<void()> redraw_;
  bool pending_ = false;
};

}  // namespace compensim::widgets
