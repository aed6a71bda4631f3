// A window geometry restored from the settings is kept on the screen it lands on: a session
// saved on a larger screen (1280 × 850 at +160+75) must not put the run bar below the bottom of
// a 1366 × 768 one (docs/gui.md, "Session").
#pragma once

#include <QRect>

class QWidget;

namespace compensim::gui {

/// `frame` shrunk to at most `available`'s size and moved, as little as it takes, inside it.
QRect fittedFrame(const QRect& frame, const QRect& available);

/// Fits a top-level window's frame into the available area (without panels and docks of the
/// desktop) of the screen its centre is on, else of the primary screen. A maximised or full-
/// screen window is the window system's to place.
void fitToScreen(QWidget* window);

}  // namespace compensim::gui
