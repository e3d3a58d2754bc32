#pragma once
// Piecewise-constant density over [0,1)² on a W × H grid of cells (row 0 at t = 0): a marginal
// over rows and one conditional per row (pbrt's Distribution2D, Pharr et al. §13.6.7), for
// importance-sampling environment maps. sample() is continuous within the chosen cell, so the
// density is exactly pdf() everywhere.
#include <algorithm>
#include <span>
#include <vector>

#include "math/vec.h"
#include "sampling/distribution1d.h"

namespace quartet {

class Distribution2D {
 public:
  Distribution2D() = default;
  // weights[row * width + col] ≥ 0 (negative and non-finite count as 0).
  Distribution2D(std::span<const float> weights, int width, int height)
      : width_(width), height_(height) {
    rows_.reserve(height);
    std::vector<float> rowSums(height);
    for (int y = 0; y < height; ++y) {
      rows_.emplace_back(weights.subspan(static_cast<size_t>(y) * width, width));
      rowSums[y] = static_cast<float>(rows_.back().total());
    }
    marginal_ = Distribution1D(rowSums);
  }

  bool empty() const { return !(marginal_.total() > 0.0); }
  int width() const { return width_; }
  int height() const { return height_; }

  // A point (s, t) ∈ [0,1)² with density *pdf (with respect to area in [0,1)²).
  vec2 sample(vec2 u, float* pdf) const {
    float rowPmf = 0.f, colPmf = 0.f, ru = 0.f, cu = 0.f;
    const size_t row = marginal_.sample(u.y, &rowPmf, &ru);
    const size_t col = rows_[row].sample(u.x, &colPmf, &cu);
    *pdf = rowPmf * colPmf * static_cast<float>(width_) * static_cast<float>(height_);
    // (i + u)/n rounds to 1 for u just below 1: keep the point inside its cell's [0,1) range.
    constexpr float kBelowOne = 0x1.fffffep-1f;
    return vec2(std::min((static_cast<float>(col) + cu) / static_cast<float>(width_), kBelowOne),
                std::min((static_cast<float>(row) + ru) / static_cast<float>(height_), kBelowOne));
  }

  float pdf(vec2 st) const {
    if (empty()) return 0.f;
    const int col = std::clamp(static_cast<int>(st.x * static_cast<float>(width_)), 0, width_ - 1);
    const int row =
        std::clamp(static_cast<int>(st.y * static_cast<float>(height_)), 0, height_ - 1);
    return marginal_.pmf(row) * rows_[row].pmf(col) * static_cast<float>(width_) *
           static_cast<float>(height_);
  }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Distribution1D> rows_;
  Distribution1D marginal_;
};

}  // namespace quartet
