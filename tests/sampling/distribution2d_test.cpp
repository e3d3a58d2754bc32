// The piecewise-constant 2D density (sampling/distribution2d.h): cells are chosen in proportion
// to their weights, and the density sample() reports is pdf()'s.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "sampling/distribution2d.h"
#include "sampling/rng.h"

namespace quartet {
namespace {

TEST(Distribution2D, CellsAreChosenInProportionToTheirWeights) {
  const std::vector<float> w = {1, 0, 3, 0, 0, 6};  // 3 × 2
  const Distribution2D d(w, 3, 2);
  Rng rng(3);
  std::array<int, 6> count{};
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    float pdf = 0.f;
    const vec2 st = d.sample(vec2(rng.uniform(), rng.uniform()), &pdf);
    const int cell = static_cast<int>(st.y * 2) * 3 + static_cast<int>(st.x * 3);
    ASSERT_NEAR(pdf, d.pdf(st), 1e-5f);
    ASSERT_NEAR(pdf, w[cell] / 10.f * 6.f, 1e-4f);
    ++count[cell];
  }
  for (int c = 0; c < 6; ++c) {
    const double p = w[c] / 10.0;
    EXPECT_NEAR(count[c] / double(n), p, 4 * std::sqrt(p * (1 - p) / n) + 1e-9) << c;
  }
}

}  // namespace
}  // namespace quartet
