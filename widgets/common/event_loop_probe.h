// Measures how responsive the GUI thread is: a 5 ms timer records the longest gap between its
// ticks (an event-loop stall shows as a long gap). Used by the tests and docs/gui.md's figures.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace compensim::widgets {

class EventLoopProbe : public QObject {
  Q_OBJECT

 public:
  explicit EventLoopProbe(QObject* parent = nullptr);
  void start();
  void stop();
  /// Longest gap between two ticks since start(), in milliseconds (5 ms when never stalled).
  double longestGapMs() const { return longest_ms_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ns_ = 0;
  double longest_ms_ = 0;
};

}  // namespace compensim::widgets
