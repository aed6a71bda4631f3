#pragma once
// Every interval the window waits or throttles by, in one place (docs/gui.md, "Timing"): they
// trade how live the window looks against the repaint cost of software OpenGL.

#include <chrono>

namespace compensim::widgets {

/// Progress updates from the engine's threads: each repaints the window (with the 3-D view, a
/// whole-window composition in software OpenGL); twenty a second read as continuous.
inline constexpr std::chrono::milliseconds kGuiProgressInterval{50};

/// Sweep points arrive as fast as they finish (hundreds a second for small studies), and every
/// result panel redraws on a change: arrivals are coalesced into one change per interval.
inline constexpr int kPointCoalescing_ms = 100;

/// A 3-D render costs tens of milliseconds in software OpenGL: while points stream in, the
/// surface renders at most once per interval; the last point renders at once.
inline constexpr int kStreamingRenderInterval_ms = 400;

/// How long a confirmation (saved, exported, copied) stays in the status bar.
inline constexpr int kConfirmationTimeout_ms = 6000;

}  // namespace compensim::widgets
