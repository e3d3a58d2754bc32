#pragma once
// The GUI's own timing, kept to show that the window stays responsive while the render thread
// runs (the GUI frame is to stay under 20 ms): per frame, the CPU work of building and submitting
// it and the interval between successive presents. A fixed ring: no allocation per frame.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <string>

namespace quartet {

class FrameTimes {
 public:
  void add(double workMs, double intervalMs) {
    work_[next_] = workMs;
    interval_[next_] = intervalMs;
    next_ = (next_ + 1) % kCapacity;
    count_ = std::min(count_ + 1, kCapacity);
    ++frames_;
  }
  // "N frames; work median A ms, p95 B ms; interval median C ms, p95 D ms" over the last frames.
  std::string summary() const {
    if (count_ == 0) return "no frames";
    char line[160];
    std::snprintf(
        line, sizeof line,
        "%zu frames; GUI work median %.2f ms, p95 %.2f ms; frame interval median %.1f ms, "
        "p95 %.1f ms",
        frames_, quantile(work_, 0.5), quantile(work_, 0.95), quantile(interval_, 0.5),
        quantile(interval_, 0.95));
    return line;
  }

 private:
  static constexpr size_t kCapacity = 4096;
  double quantile(const std::array<double, kCapacity>& values, double q) const {
    std::array<double, kCapacity> sorted;
    std::copy_n(values.begin(), count_, sorted.begin());
    const size_t k = std::min(count_ - 1, static_cast<size_t>(q * double(count_)));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.begin() + count_);
    return sorted[k];
  }
  std::array<double, kCapacity> work_{}, interval_{};
  size_t next_ = 0, count_ = 0, frames_ = 0;
};

}  // namespace quartet
