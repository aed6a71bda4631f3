#include "gui/window_geometry.h"

#include <algorithm>

#include <QGuiApplication>
#include <QMargins>
#include <QScreen>
#include <QWidget>

namespace compensim::gui {

QRect fittedFrame(const QRect& frame, const QRect& available) {
  const QSize size = frame.size().boundedTo(available.size());
  const int x = std::clamp(frame.x(), available.x(), available.x() + available.width() - size.width());
  const int y = std::clamp(frame.y(), available.y(), available.y() + available.height() - size.height());
  return {QPoint(x, y), size};
}

void fitToScreen(QWidget* window) {
  if (window->isMaximized() || window->isFullScreen()) return;
  const QScreen* screen = QGuiApplication::screenAt(window->geometry().center());
  if (!screen) screen = QGuiApplication::primaryScreen();
  if (!screen) return;
  const QRect frame = window->frameGeometry(), client = window->geometry();
  // The window system's frame (title bar, borders) around the client area, none before it shows.
  const QMargins decoration(client.left() - frame.left(), client.top() - frame.top(),
                            frame.right() - client.right(), frame.bottom() - client.bottom());
  const QRect fitted = fittedFrame(frame, screen->availableGeometry());
  window->resize(fitted.marginsRemoved(decoration).size());
  window->move(fitted.topLeft());  // a window's position is its frame's
}

}  // namespace compensim::gui
