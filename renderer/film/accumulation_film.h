#pragma once
// Per-pixel sums of radiance samples in double precision (method.md §7.6): a float sum stops
// absorbing new samples after ~1e7 of them, a double after ~1e15.
#include <cstdint>
#include <vector>

#include "math/vec.h"

namespace quartet {

class AccumulationFilm {
 public:
  AccumulationFilm(int width, int height)
      : width_(width), height_(height), sum_(static_cast<size_t>(width) * height, dvec3(0.0)) {}

  int width() const { return width_; }
  int height() const { return height_; }
  size_t pixelCount() const { return sum_.size(); }

  void add(size_t pixel, vec3 value) { sum_[pixel] += dvec3(value); }
  void addSamplesPerPixel(uint64_t n) { samplesPerPixel_ += n; }
  uint64_t samplesPerPixel() const { return samplesPerPixel_; }
  void clear() {
    std::fill(sum_.begin(), sum_.end(), dvec3(0.0));
    samplesPerPixel_ = 0;
  }

  // Mean radiance per pixel as interleaved float RGB, row 0 at the top.
  std::vector<float> meanRgb() const {
    std::vector<float> out(sum_.size() * 3, 0.f);
    if (samplesPerPixel_ == 0) return out;
    const double inv = 1.0 / static_cast<double>(samplesPerPixel_);
    for (size_t i = 0; i < sum_.size(); ++i)
      for (int c = 0; c < 3; ++c) out[3 * i + c] = static_cast<float>(sum_[i][c] * inv);
    return out;
  }

 private:
  int width_, height_;
  std::vector<dvec3> sum_;
  uint64_t samplesPerPixel_ = 0;
};

}  // namespace quartet
