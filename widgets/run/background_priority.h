// Simulation threads yield to the GUI thread. On a machine without a GPU, OpenGL (the 3-D
// surface, and Qt composing a window that holds an OpenGL widget) runs on the CPU cores that
// the Monte Carlo workers keep busy; at equal priority a composition then takes several times
// longer and the window stalls. Workers at a lower priority take all the CPU the GUI leaves idle, so
// a run is not slower when nobody touches the window.
#pragma once

namespace compensim::widgets {

/// How much lower than the GUI thread the simulation threads run, in nice levels (Linux:
/// 10 levels ≈ a tenth of the CPU share of a nice-0 thread when both want the same core).
inline constexpr int kWorkerNiceIncrement = 10;

/// Lowers the calling thread's scheduling priority by `nice_increment` levels (capped at the
/// lowest). Threads it creates afterwards inherit the lower priority — the core's worker pool
/// among them. Only this thread changes, never the process. Returns false where the platform
/// has no per-thread priority or the call is refused (then nothing changes).
bool lowerCurrentThreadPriority(int nice_increment = kWorkerNiceIncrement);

}  // namespace compensim::widgets
