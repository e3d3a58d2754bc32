// Long accumulations do not drift: the path tracer's film over 1e9 samples of one pixel
// and the SPPM film over 1e6 iterations (1e9 emitted paths), whose radius must also stay
// positive and finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "film/accumulation_film.h"
#include "film/sppm_film.h"

namespace quartet {
namespace {

TEST(FilmDrift, OneBillionSamplesOfOnePixelKeepTheirMean) {
  // Recursive summation of n terms errs by at most (n − 1)·u·Σ|x_i| (Higham, "Accuracy and
  // Stability of Numerical Algorithms", §4.2), u = 2^-53 for double: 1.1e-7 relative for n = 1e9,
  // plus half a float ulp (6e-8) when meanRgb rounds the mean to float; 3e-7 covers both. A float
  // accumulator stops growing near 2^24 samples and would be off by ~98% here.
  constexpr uint64_t kSamples = 1000000000;
  const vec3 value(0.1f, 1.f / 3.f, 7.77f);
  AccumulationFilm film(1, 1);
  for (uint64_t i = 0; i < kSamples; ++i) film.add(0, value);
  film.addSamplesPerPixel(kSamples);
  const std::vector<float> mean = film.meanRgb();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], value[c], 3e-7 * value[c]) << "channel " << c;
}

struct SppmRun {
  double alpha;
  float r0;
  uint32_t photonsPerIteration;  // M_j
};

class SppmDrift : public ::testing::TestWithParam<SppmRun> {};

// A uniform radiance field seen through the kernel: every iteration deposits flux L0·π r_i² per
// emitted path into the disc of the current radius r_i. With exact arithmetic the SPPM update
// keeps τ_i = N_ref·L0·π r_i²·i, so the estimate τ/(π r² N_e) is L0 after every iteration, and
// r_i²/r_0² = Π_k (n_k + α m)/(n_k + m) with n_k = k α m. Rounding is all that can move either:
// a few double roundings per iteration, contracted by the shrink factors, so after 1e6
// iterations at most ~1e6 · 8u ≈ 1e-9 relative (u = 2^-53). One iteration's flux is float, as
// the integrator's sums are: each rounded by at most 6e-8 relative, and the estimate, a weighted
// mean of the iterations' ratios, by no more; the estimate is then rounded to float (6e-8). A
// radius kept in float drifted 1e-3 (α = 0.7) and 1e-2 (α = 0.99) here.
TEST_P(SppmDrift, RadiusStaysPositiveAndTheEstimateDoesNotDriftOverAMillionIterations) {
  const SppmRun run = GetParam();
  constexpr int kIterations = 1000000;
  constexpr double kPhotonsPerIteration = 1000.0;  // M: 1e6 iterations are 1e9 emitted paths
  constexpr double kRadiance = 3.0;
  SppmFilm film(1, 1);
  const float footprint = run.r0;
  film.initializeRadii({&footprint, 1}, 1.f);
  std::vector<vec3> phi(1);
  const std::vector<uint32_t> photons(1, run.photonsPerIteration);
  const std::vector<vec3> direct(1, vec3(0.f));
  long double logShrink = 0.0L;
  double previous = film.pixels()[0].radius;
  for (int i = 0; i < kIterations; ++i) {
    phi[0] = vec3(kRadiance * 3.141592653589793 * previous * previous);
    film.update(phi, photons, kPhotonsPerIteration, run.alpha, direct);
    const long double n = static_cast<long double>(i) * run.alpha;
    logShrink += std::log((n + run.alpha) / (n + 1.0L));
    const double radius = film.pixels()[0].radius;
    ASSERT_TRUE(std::isfinite(radius) && radius > 0.0 && radius < previous)
        << "iteration " << i << ": " << radius;
    previous = radius;
  }
  const double expectedRadius = run.r0 * std::exp(0.5L * logShrink);
  EXPECT_NEAR(film.pixels()[0].radius / expectedRadius, 1.0, 1e-9);
  EXPECT_NEAR(film.radiance()[0] / kRadiance, 1.0, 2e-7);
  EXPECT_GT(film.radii()[0], 0.f);  // what the hash grid and the viewer get
}

// With photons arriving every iteration r² shrinks as i^−(1/α − 1): α = 0.5 as 1/i, α = 0.99
// barely (the regime where a float radius froze); r0 as at 1e-3 and 1e5 scene scales. A much
// smaller α is left out: at α = 0.01 that is i^−99, below any floating-point range within a few
// dozen such iterations (in a render the disc then stops catching photons and stops shrinking).
INSTANTIATE_TEST_SUITE_P(AlphaAndScale, SppmDrift,
                         ::testing::Values(SppmRun{0.7, 1e-2f, 1}, SppmRun{0.7, 1e-5f, 100000},
                                           SppmRun{0.7, 1e3f, 1}, SppmRun{0.5, 1e-5f, 1},
                                           SppmRun{0.99, 1e-2f, 1000}));

}  // namespace
}  // namespace quartet
