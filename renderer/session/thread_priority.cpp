#include "session/thread_priority.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#endif

namespace quartet {

#if defined(__linux__)
// On Linux, PRIO_PROCESS with a thread id sets that one thread's nice value (setpriority(2),
// "BUGS": the threads of a process do not share it).
bool lowerThreadPriority(int increment) {
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, tid);
  if (errno != 0) return false;
  return setpriority(PRIO_PROCESS, tid, current + increment) == 0;
}

int threadNiceValue() {
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  return errno == 0 ? nice : 0;
}
#else
bool lowerThreadPriority(int) {
  return false;
}
int threadNiceValue() {
  return 0;
}
#endif

}  // namespace quartet
