#pragma once
// The session's log: lines from any thread, read by the Log panel and mirrored to stderr.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace quartet {

enum class LogLevel : uint8_t { Info, Warning, Error };

struct LogLine {
  uint64_t sequence = 0;
  double seconds = 0.0;  // since the log was created
  LogLevel level = LogLevel::Info;
  std::string text;
};

class SessionLog {
 public:
  explicit SessionLog(bool mirrorToStderr = true);
  void add(LogLevel level, std::string text);
  void info(std::string text) { add(LogLevel::Info, std::move(text)); }
  void warning(std::string text) { add(LogLevel::Warning, std::move(text)); }
  void error(std::string text) { add(LogLevel::Error, std::move(text)); }
  // Lines with sequence > after (at most the newest kCapacity), appended to *out.
  uint64_t linesAfter(uint64_t after, std::vector<LogLine>* out) const;

  static constexpr size_t kCapacity = 2000;

 private:
  mutable std::mutex mutex_;
  std::vector<LogLine> lines_;
  uint64_t next_ = 1;
  double start_;
  bool mirror_;
};

}  // namespace quartet
