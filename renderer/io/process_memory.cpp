#include "io/process_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>

namespace quartet {
namespace {

double cgroupLimitBytes() {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  for (const char* file :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(file);
    std::string word;
    if (!(in >> word) || word == "max") continue;
    try {
      return std::stod(word);
    } catch (const std::exception&) {
      return kNone;
    }
  }
  return kNone;
}

double rlimitBytes(int resource) {
  rlimit limit{};
  if (::getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
    return std::numeric_limits<double>::infinity();
  return static_cast<double>(limit.rlim_cur);
}

}  // namespace

double usableMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGESIZE);
  double usable = pages > 0 && pageSize > 0 ? static_cast<double>(pages) * pageSize
                                            : std::numeric_limits<double>::infinity();
  usable = std::min({usable, rlimitBytes(RLIMIT_AS), rlimitBytes(RLIMIT_DATA), cgroupLimitBytes()});
  return usable;
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes < 10e9 ? "%.1f GB" : "%.0f GB", bytes / 1e9);
  return text;
}

}  // namespace quartet
