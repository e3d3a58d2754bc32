// An iteration watched by a viewer (IterationControl, issue 11): run in pieces it gives the same
// image as in one piece; it shows the direct light first, then running estimates that approach
// the landed image; a cancel stops it within a piece.
#include <gtest/gtest.h>

#include <atomic>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

PhotonSettings watchedSettings(const char* method) {
  PhotonSettings s;
  s.method = method;
  s.width = s.height = 32;
  s.photonsPerIteration = 40000;
  s.seed = 3;
  s.seedCandidates = 5000;
  s.threads = 2;
  return s;
}

const LoadedScene& box() {
  static LoadedScene ls("cornell-box.gltf");
  return ls;
}

struct Watched {
  std::vector<IterationProgress> progress;
  std::vector<float> image;
};

// Two iterations with a progress period of 0 (a piece of ~256 paths, a call after every piece).
Watched runWatched(const char* method) {
  PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, watchedSettings(method));
  Watched w;
  IterationControl control;
  control.progressPeriod = 1e-9;
  control.onProgress = [&](const IterationProgress& p) { w.progress.push_back(p); };
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(integrator.runIteration(&control));
  w.image = integrator.radiance();
  return w;
}

class RunningEstimateTest : public ::testing::TestWithParam<const char*> {};

TEST_P(RunningEstimateTest, PiecesChangeNothingAndTheEstimateApproachesTheImage) {
  PhotonIntegrator whole(box().scene, *box().bvh, box().camera, watchedSettings(GetParam()));
  whole.runIteration();
  const std::vector<float> afterOne = whole.radiance();
  whole.runIteration();
  const Watched w = runWatched(GetParam());
  // Bit for bit: each worker traces the same paths in the same order however the pass is cut.
  ASSERT_EQ(w.image, whole.radiance());

  ASSERT_GE(w.progress.size(), 4u);
  // First the camera pass's direct light, then the probe's progress over it, then estimates.
  EXPECT_TRUE(w.progress.front().directOnly);
  size_t probing = 0, estimates = 0;
  for (const IterationProgress& p : w.progress) {
    probing += p.probing;
    estimates += !p.directOnly;
    EXPECT_EQ(p.radiance.size(), afterOne.size());
    EXPECT_GE(p.fraction, 0.0);
    EXPECT_LE(p.fraction, 1.0);
  }
  EXPECT_GT(probing, 0u);
  EXPECT_GT(estimates, 2u);

  // The last estimate of iteration 2 (most of its paths traced, extrapolated) is closer to the
  // landed image than iteration 1's image is: it carries iteration 1 plus most of 2. Mean
  // absolute difference over the image, a loose but failing-when-wrong comparison (a running
  // estimate without the extrapolation or the chains' scales is off by the missing fraction).
  const IterationProgress* last = nullptr;
  for (const IterationProgress& p : w.progress)
    if (!p.directOnly) last = &p;
  ASSERT_NE(last, nullptr);
  EXPECT_GT(last->fraction, 0.5);
  auto meanOf = [](const std::vector<float>& v) {
    double s = 0.0;
    for (float x : v) s += x;
    return s / double(v.size());
  };
  const double final = meanOf(w.image);
  // A missing extrapolation would put the estimate's photon term at `fraction` of its value.
  EXPECT_NEAR(meanOf(last->radiance), final, 0.5 * (1.0 - last->fraction) * final + 0.02 * final);
  // Pixel by pixel: the estimate at ~99% of the pass differs from the landed image by that last
  // percent of photons, far less than iteration 1's image does (which lacks all of iteration 2).
  double dLast = 0.0, dOne = 0.0;
  for (size_t i = 0; i < w.image.size(); ++i) {
    dLast += double(last->radiance[i] - w.image[i]) * (last->radiance[i] - w.image[i]);
    dOne += double(afterOne[i] - w.image[i]) * (afterOne[i] - w.image[i]);
  }
  EXPECT_LT(dLast, 0.1 * dOne);
}

// 10^8 paths per iteration: hours in one piece, so only a working cancel lets the test end.
TEST_P(RunningEstimateTest, CancelStopsTheProbeAndTheLightPass) {
  for (bool duringProbe : {true, false}) {
    PhotonSettings s = watchedSettings(GetParam());
    s.photonsPerIteration = 100000000;
    if (!duringProbe) s.radiusScale = 2.f;  // no probe: straight to the light pass
    PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, s);
    std::atomic<bool> cancel{false};
    IterationControl control;
    control.cancel = &cancel;
    control.progressPeriod = 0.02;
    int seen = 0;
    control.onProgress = [&](const IterationProgress& p) {
      const bool counts = duringProbe ? p.probing : !p.directOnly;
      if (counts && ++seen == 3) cancel.store(true);
    };
    EXPECT_FALSE(integrator.runIteration(&control)) << duringProbe;
    EXPECT_EQ(seen, 3) << duringProbe;
    EXPECT_EQ(integrator.stats().iterations, 0u);
  }
}

// The first camera pass runs in pieces when watched (a partial direct image after each), and
// a cancel raised at the first of them stops it at the next piece boundary: one frame, no
// iteration.
TEST_P(RunningEstimateTest, CancelStopsTheFirstCameraPass) {
  PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, watchedSettings(GetParam()));
  std::atomic<bool> cancel{false};
  IterationControl control;
  control.cancel = &cancel;
  control.progressPeriod = 1e-9;
  int directFrames = 0, otherFrames = 0;
  double fraction = -1.0;
  control.onProgress = [&](const IterationProgress& p) {
    (p.directOnly ? directFrames : otherFrames)++;
    fraction = p.fraction;
    cancel.store(true);
  };
  EXPECT_FALSE(integrator.runIteration(&control));
  EXPECT_EQ(directFrames, 1);
  EXPECT_GT(fraction, 0.0);
  EXPECT_LT(fraction, 1.0);  // shown from inside the pass, not after it
  EXPECT_EQ(otherFrames, 0);
  EXPECT_EQ(integrator.stats().iterations, 0u);
}

INSTANTIATE_TEST_SUITE_P(Methods, RunningEstimateTest,
                         ::testing::Values("sppm", "rapt", "fourchain"));

TEST(SppmFilm, TentativeRadianceIsTheUpdatedRadiance) {
  SppmFilm film(3, 1), copy(3, 1);
  const std::vector<float> footprint{0.1f, 0.2f, 0.f};
  film.initializeRadii(footprint, 2.f);
  copy.initializeRadii(footprint, 2.f);
  // update() takes one iteration's float sums, the running estimate their double sum.
  const std::vector<vec3> phi{vec3(1e-3f, 2e-3f, 3e-3f), vec3(0.f), vec3(5e-4f)};
  const std::vector<dvec3> phiD{dvec3(phi[0]), dvec3(phi[1]), dvec3(phi[2])};
  const std::vector<uint32_t> photons{4, 0, 2};
  const std::vector<double> photonsD{4.0, 0.0, 2.0};
  const std::vector<vec3> direct{vec3(0.1f), vec3(0.2f), vec3(0.f)};
  for (int i = 0; i < 2; ++i) {
    const std::vector<float> tentative =
        film.tentativeRadiance(phiD, photonsD, 1000.0, 0.7, direct);
    film.update(phi, photons, 1000.0, 0.7, direct);
    EXPECT_EQ(tentative, film.radiance());
  }
}

// The integrator updates the film in pixel ranges on its workers (beginUpdate, updatePixels per
// range, finishUpdate): the result must be update()'s, bit for bit, in any order of the ranges,
// per-chain τ included.
TEST(SppmFilm, UpdateInRangesIsTheWholeUpdate) {
  constexpr int n = 7;
  SppmFilm whole(n, 1), parts(n, 1);
  std::vector<float> footprint(n);
  std::vector<vec3> phi(n), direct(n);
  std::vector<uint32_t> photons(n);
  std::vector<std::vector<dvec3>> chain(2, std::vector<dvec3>(n));
  for (int j = 0; j < n; ++j) {
    footprint[j] = 0.05f * (j + 1);
    phi[j] = vec3(1e-3f * j, 2e-4f, 3e-3f / (j + 1));
    direct[j] = vec3(0.01f * j);
    photons[j] = static_cast<uint32_t>(j % 3);
    chain[0][j] = dvec3(phi[j]) * 0.25;
    chain[1][j] = dvec3(phi[j]) * 0.75;
  }
  whole.initializeRadii(footprint, 1.5f);
  parts.initializeRadii(footprint, 1.5f);
  for (int iteration = 0; iteration < 3; ++iteration) {
    whole.update(phi, photons, 500.0, 0.7, direct, chain);
    parts.beginUpdate(chain.size());
    parts.updatePixels(4, n, phi, photons, 500.0, 0.7, direct, chain);  // out of order
    parts.updatePixels(0, 4, phi, photons, 500.0, 0.7, direct, chain);
    parts.finishUpdate(500.0);
  }
  EXPECT_EQ(parts.iterations(), whole.iterations());
  EXPECT_EQ(parts.emittedPaths(), whole.emittedPaths());
  EXPECT_EQ(parts.radiance(), whole.radiance());
  for (int c = 0; c < 2; ++c) EXPECT_EQ(parts.chainRadiance(c), whole.chainRadiance(c));
  for (int j = 0; j < n; ++j) EXPECT_EQ(parts.pixels()[j].radius, whole.pixels()[j].radius) << j;
}

}  // namespace
}  // namespace quartet
