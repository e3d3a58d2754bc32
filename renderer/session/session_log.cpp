#include "session/session_log.h"

#include <chrono>
#include <cstdio>

namespace quartet {
namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

SessionLog::SessionLog(bool mirrorToStderr) : start_(now()), mirror_(mirrorToStderr) {}

void SessionLog::add(LogLevel level, std::string text) {
  if (mirror_) {
    const char* prefix = level == LogLevel::Error     ? "error: "
                         : level == LogLevel::Warning ? "warning: "
                                                      : "";
    std::fprintf(stderr, "quartet: %s%s\n", prefix, text.c_str());
  }
  std::lock_guard lock(mutex_);
  if (lines_.size() >= kCapacity) lines_.erase(lines_.begin(), lines_.begin() + kCapacity / 4);
  lines_.push_back({next_++, now() - start_, level, std::move(text)});
}

uint64_t SessionLog::linesAfter(uint64_t after, std::vector<LogLine>* out) const {
  std::lock_guard lock(mutex_);
  for (const LogLine& line : lines_)
    if (line.sequence > after) out->push_back(line);
  return next_ - 1;
}

}  // namespace quartet
