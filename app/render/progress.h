#pragma once
// Progress on stderr: a redrawn bar with rate and ETA on a terminal, plain lines otherwise (so
// logs and CI output stay readable).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace quartet {

class ProgressReporter {
 public:
  // total: the budget in `unit`s (passes, iterations) or seconds when byTime.
  ProgressReporter(double total, bool byTime, std::string unit)
      : total_(total),
        byTime_(byTime),
        unit_(std::move(unit)),
        tty_(isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()),
        lastPrint_(start_) {}

  void update(double done, double elapsed, double rate, const char* rateUnit) {
    const auto now = std::chrono::steady_clock::now();
    const double sinceLast = std::chrono::duration<double>(now - lastPrint_).count();
    const double fraction = total_ > 0 ? std::min(1.0, (byTime_ ? elapsed : done) / total_) : 1.0;
    // A terminal gets ~10 redraws a second; a log one line per 10% or per 10 s.
    if (tty_ ? sinceLast < 0.1 : (fraction < nextFraction_ && sinceLast < 10.0)) return;
    lastPrint_ = now;
    nextFraction_ = std::min(1.0, std::floor(fraction * 10.0 + 1e-9) / 10.0 + 0.1);
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(fraction * kWidth);
      std::fprintf(stderr, "\r[%s%s] %3.0f%%  %.0f %s  %.3g %s  %.1fs  ETA %.1fs   ",
                   std::string(filled, '#').c_str(), std::string(kWidth - filled, ' ').c_str(),
                   fraction * 100.0, done, unit_.c_str(), rate, rateUnit, elapsed, eta);
    } else {
      std::fprintf(stderr, "progress: %3.0f%%  %.0f %s  %.3g %s  %.1fs elapsed  ETA %.1fs\n",
                   fraction * 100.0, done, unit_.c_str(), rate, rateUnit, elapsed, eta);
    }
    std::fflush(stderr);
  }
  void finish() {
    if (tty_) std::fputc('\n', stderr);
  }

 private:
  double total_;
  bool byTime_;
  std::string unit_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  double nextFraction_ = 0.0;
};

}  // namespace quartet
