// An iteration watched by a viewer (IterationControl): run in pieces it gives the same
// image as in one piece; it shows the direct light first, then running estimates that approach
// the landed image; a cancel stops it within a piece.
#include <gtest/gtest.h>

#include <atomic>

#include "photon_test_util.h"

namespace quartet {
namespace {

using namespace test;

PhotonSettings watchedSettings() {
  PhotonSettings s;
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
  PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, method, watchedSettings());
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
  PhotonIntegrator whole(box().scene, *box().bvh, box().camera, GetParam(), watchedSettings());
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

// M = 10^8 light paths per iteration: hours in one piece, so only a working cancel lets the test
// end.
TEST_P(RunningEstimateTest, CancelStopsTheProbeAndTheLightPass) {
  for (bool duringProbe : {true, false}) {
    PhotonSettings s = watchedSettings();
    s.photonsPerIteration = 100000000;
    if (!duringProbe) s.radiusScale = 2.f;  // no probe: straight to the light pass
    PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, GetParam(), s);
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
  PhotonIntegrator integrator(box().scene, *box().bvh, box().camera, GetParam(), watchedSettings());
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

}  // namespace
}  // namespace quartet
