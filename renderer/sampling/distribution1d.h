#pragma once
// Piecewise-constant discrete distribution with a CDF, for choosing emitters by power.
// Sampling is a binary search (log n), and the remapped sample is returned so one coordinate
// can drive both the choice and a continuous warp.
#include <algorithm>
#include <span>
#include <vector>

namespace quartet {

class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::span<const float> weights) {
    cdf_.resize(weights.size() + 1);
    cdf_[0] = 0.0;
    double sum = 0.0;
    for (size_t i = 0; i < weights.size(); ++i) {
      sum += weights[i] > 0.f ? weights[i] : 0.0;
      cdf_[i + 1] = sum;
    }
    total_ = sum;
    if (sum > 0.0)
      for (auto& c : cdf_) c /= sum;
  }
  size_t size() const { return cdf_.empty() ? 0 : cdf_.size() - 1; }
  double total() const { return total_; }
  float pmf(size_t i) const { return static_cast<float>(cdf_[i + 1] - cdf_[i]); }

  // Returns index i with probability pmf(i); *remapped is u rescaled to [0,1) within bucket i.
  size_t sample(float u, float* pmfOut = nullptr, float* remapped = nullptr) const {
    auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), static_cast<double>(u));
    size_t i = std::min<size_t>(static_cast<size_t>(it - cdf_.begin()) - 1, size() - 1);
    while (i > 0 && pmf(i) == 0.f) --i;  // u exactly on a boundary of a zero bucket
    double width = cdf_[i + 1] - cdf_[i];
    if (pmfOut) *pmfOut = static_cast<float>(width);
    if (remapped)
      *remapped =
          width > 0.0 ? std::min(static_cast<float>((u - cdf_[i]) / width), 0x1.fffffep-1f) : 0.f;
    return i;
  }

 private:
  std::vector<double> cdf_;
  double total_ = 0.0;
};

}  // namespace quartet
