#include "run/background_priority.h"

#include <algorithm>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <cerrno>
#endif

namespace compensim::widgets {

bool lowerCurrentThreadPriority(int nice_increment) {
#if defined(__linux__)
  // On Linux the nice value belongs to each thread (man 2 setpriority, "BUGS"): PRIO_PROCESS
  // with a thread id changes that thread alone, and new threads copy it from their creator.
  const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, tid);
  if (current == -1 && errno != 0) return false;
  const int lowest = 19;
  return ::setpriority(PRIO_PROCESS, tid, std::min(lowest, current + nice_increment)) == 0;
#else
  (void)nice_increment;
  return false;
#endif
}

}  // namespace compensim::widgets
