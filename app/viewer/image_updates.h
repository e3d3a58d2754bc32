#pragma once
// What the user sees refresh (at least twice a second is the aim, whatever an iteration costs):
// the arrivals of new frames on the GUI thread (each brings new statistics and progress), how
// many of them changed the image, and the longest wait between two arrivals.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace quartet {

class ImageUpdates {
 public:
  using Clock = std::chrono::steady_clock;
  void add(Clock::time_point t, bool imageChanged) {
    if (frames_ > 0) longestGap_ = std::max(longestGap_, seconds(t - last_));
    last_ = t;
    ++frames_;
    changed_ += imageChanged;
  }
  // Counts the wait since the last frame as a gap too: a render stuck after its last frame
  // shows in the summary at quit.
  std::string summary(Clock::time_point now) const {
    if (frames_ == 0) return "no frames from the renderer";
    char line[160];
    std::snprintf(line, sizeof line,
                  "%zu frames from the renderer (%zu with a new image), longest wait between two "
                  "%.2f s",
                  frames_, changed_, std::max(longestGap_, seconds(now - last_)));
    return line;
  }

 private:
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  Clock::time_point last_{};
  double longestGap_ = 0.0;
  size_t frames_ = 0, changed_ = 0;
};

}  // namespace quartet
