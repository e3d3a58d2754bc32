// What each hard scene is built to be, and what Quartet must do in it beyond staying finite
// (assets/README.md, "Hard scenes"): black where no light can arrive, repaired normals, a tiny
// visible fraction, scale invariance.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hard_scenes.h"
#include "metrics/error_metrics.h"

namespace quartet {
namespace {

using test::hardScene;

bool hasWarningContaining(const Scene& s, const std::string& text) {
  for (const std::string& w : s.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

PhotonSettings small() {
  PhotonSettings s;
  s.width = s.height = 16;
  s.photonsPerIteration = 2000;
  s.seedCandidates = 1000;
  s.threads = 2;
  return s;
}

// Renders `hs` with every photon method and the path tracer and expects an exactly black image
// (not merely small) of surfaces the camera does see, with statistics saying no visible path was
// found, so b_c of every chain after L0 is still unknown (0).
void expectExactlyBlack(const test::HardScene& hs, const PhotonSettings& base,
                        float minMeanRadius) {
  for (const PhotonMethod& m : kPhotonMethods) {
    SCOPED_TRACE(std::string(m.name));
    PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, m.name, base);
    for (int i = 0; i < 3; ++i) integrator.runIteration();
    EXPECT_TRUE(test::allZero(integrator.radiance()));
    const PhotonStats& st = integrator.stats();
    EXPECT_FALSE(st.visiblePathFound);
    EXPECT_EQ(st.uniformVisible, 0u);
    EXPECT_EQ(st.visibleFraction, 0.0);
    EXPECT_EQ(st.deposits, 0u);
    EXPECT_EQ(st.validPoints, static_cast<uint64_t>(base.width) * base.height);
    // The radius the kernel had to reach through the walls with (else the test proves nothing).
    EXPECT_GE(st.meanRadius, minMeanRadius);
    for (int c = 1; c < kChainCount; ++c)
      if (st.chains[c].enabled) {
        EXPECT_EQ(st.chains[c].normalization, 0.0) << "chain " << c;
        EXPECT_EQ(st.chains[c].samplesTotal, 0u) << "chain " << c;
      }
  }
  PathTracerSettings s;
  s.width = base.width;
  s.height = base.height;
  PathTracer pt(hs.scene, *hs.bvh, hs.camera, s);
  for (int i = 0; i < 16; ++i) pt.renderPass();
  EXPECT_TRUE(test::allZero(pt.film().meanRgb()));
}

// No light path can leave the sealed box (20 cm walls), at the automatic radius of 16² pixels.
TEST(SealedLight, EveryMethodRendersExactlyBlackAndReportsNoVisiblePath) {
  expectExactlyBlack(hardScene("sealed-light"), small(), 0.f);
}

// The box with 2 cm walls on the floor (tools/assetgen scene comment): at 24² and 32² the mean
// radius after 3 iterations is 5–10× the wall (0.1–0.2 m), so photons on the box's inner floor,
// 2 cm above the room's floor and facing the same way, lie inside the ball of floor points round
// the base; only the disc test (camera/hit_key.h) keeps them out. With the old r/2 disc, sppm
// deposited 8673 photons there in 30 iterations at 32².
TEST(ThinWalledBox, EveryMethodRendersExactlyBlackAtARadiusOfSeveralWallThicknesses) {
  const test::HardScene& hs = hardScene("thin-walled-box");
  for (const int size : {24, 32}) {
    SCOPED_TRACE(size);
    PhotonSettings s = small();
    s.width = s.height = size;
    expectExactlyBlack(hs, s, 5 * 0.02f);
  }
}

// The loader drops the two zero-area triangles, repairs the 7 zero/NaN/inf vertex normals with
// the geometric normal (one warning line each), and keeps everything else.
TEST(DegenerateGeometry, LoadsWithDroppedTrianglesAndRepairedNormals) {
  const Scene& s = hardScene("degenerate-geometry").scene;
  EXPECT_TRUE(hasWarningContaining(s, "'junk': dropped 2 degenerate (zero-area) triangles"));
  EXPECT_TRUE(hasWarningContaining(
      s, "repaired 7 zero, NaN or infinite vertex normals with the geometric normal"));
  EXPECT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.triangles.size(), 29u - 2u);
  for (const vec3& n : s.normals) {
    ASSERT_TRUE(isFinite(n));
    EXPECT_NEAR(glm::length(n), 1.f, 1e-5f);
  }
  EXPECT_FLOAT_EQ(s.bounds.hi.x, 1e7f);
}

// Uniform light paths that reach a measurement point (visible, T_1 = 1) are rarer than 1e-4
// through the nearly closed door and the keyhole (assets/README.md records 1.1e-5 and 7e-6 at
// 256²). The radius is scaled to what a 256² image would have (~1 cm): with 16² pixels' own
// radius (~17 cm) the kernel reaches under the 4 cm door and the leak, not the gap, decides.
// 3e5 uniform paths: at the measured ~1e-5 about 3 are visible; a scene whose fraction had grown
// to 2e-4 (60 expected) would give fewer than 30 with probability < 1e-4 (Poisson).
class NearlySealed : public ::testing::TestWithParam<const char*> {};

TEST_P(NearlySealed, VisibleFractionOfUniformPathsIsBelow1e4) {
  const test::HardScene& hs = hardScene(GetParam());
  PhotonSettings s = small();
  s.radiusScale = 0.06f;
  s.photonsPerIteration = 100000;
  PhotonIntegrator integrator(hs.scene, *hs.bvh, hs.camera, "sppm", s);
  for (int i = 0; i < 3; ++i) integrator.runIteration();
  const PhotonStats& st = integrator.stats();
  EXPECT_EQ(st.uniformPaths, 300000u);
  EXPECT_LT(st.visibleFraction, 1e-4) << st.uniformVisible << " visible";
  EXPECT_GT(st.validPoints, 0u);
}

INSTANTIATE_TEST_SUITE_P(Doors, NearlySealed, ::testing::Values("door-nearly-closed", "keyhole"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The tiny light's radiance (2e8) over the radiance of the lit room as the path tracer sees it
// (median pixel) is the dynamic range the scene claims: above 1e6.
TEST(TinyBrightLight, DynamicRangeAboveOneMillion) {
  const test::HardScene& hs = hardScene("tiny-bright-light");
  ASSERT_EQ(hs.scene.lights.size(), 2u);  // the 2 mm quad's two triangles
  const float le = hs.scene.lights[0].intensity.x;
  EXPECT_FLOAT_EQ(le, 2e8f);
  PathTracerSettings s;
  s.width = s.height = 16;
  PathTracer pt(hs.scene, *hs.bvh, hs.camera, s);
  for (int i = 0; i < 16; ++i) pt.renderPass();
  std::vector<float> rgb = pt.film().meanRgb();
  std::nth_element(rgb.begin(), rgb.begin() + rgb.size() / 2, rgb.end());
  const float median = rgb[rgb.size() / 2];
  EXPECT_GT(median, 0.f);
  EXPECT_GT(le / median, 1e6f) << "median " << median;
}

// Radiance does not depend on scale: the path tracer with the same seed (hence the same camera
// rays and the same random numbers per pixel) renders the 1e-3 and the 1e5 room alike. Float
// rounding can still flip a decision somewhere and send one path elsewhere, so the images are
// not bit-identical: measured relMSE 1e-6 and means within 2e-4 at 64 spp. Before the ray
// offsets were scaled by the hit's error magnitude (math/ray_offset.h), origins near the
// coordinate origin moved 1/65536 absolute units off the surface, 1.5% of the 1e-3 room and 7×
// its panel's thickness: that image came out 1.1% brighter than the 1e5 one (mean over 6 seeds,
// every seed brighter) and relMSE was 0.016.
TEST(ScaleVariants, TheRoomAt1e3And1e5RendersTheSameImage) {
  std::vector<float> images[2];
  const char* names[2] = {"scale-1e-3", "scale-1e5"};
  for (int k = 0; k < 2; ++k) {
    const test::HardScene& hs = hardScene(names[k]);
    PathTracerSettings s;
    s.width = s.height = 16;
    s.threads = 2;
    PathTracer pt(hs.scene, *hs.bvh, hs.camera, s);
    for (int i = 0; i < 64; ++i) pt.renderPass();
    images[k] = pt.film().meanRgb();
  }
  const ErrorMetrics e = computeErrorMetrics(images[1], images[0]);
  EXPECT_NEAR(e.meanImage / e.meanReference, 1.0, 2e-3)
      << "means " << e.meanImage << " " << e.meanReference;
  EXPECT_LT(e.relMse, 1e-3) << "relMSE " << e.relMse;
}

}  // namespace
}  // namespace quartet
