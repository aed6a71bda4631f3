#include "common/event_loop_probe.h"

#include <algorithm>

namespace compensim::widgets {

EventLoopProbe::EventLoopProbe(QObject* parent) : QObject(parent) {
  timer_.setInterval(5);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, [this] {
    const qint64 now = clock_.nsecsElapsed();
    longest_ms_ = std::max(longest_ms_, (now - last_ns_) / 1e6);
    last_ns_ = now;
  });
}

void EventLoopProbe::start() {
  longest_ms_ = 0;
  clock_.start();
  last_ns_ = 0;
  timer_.start();
}

void EventLoopProbe::stop() {
  timer_.stop();
}

}  // namespace compensim::widgets
