#pragma once
// CPU and wall clocks for the benchmarks: on 2 shared cores CPU time is recorded beside wall
// time (deps.md pitfall 9).
#include <time.h>

#include <chrono>

namespace quartet {

inline double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}
inline double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace quartet
