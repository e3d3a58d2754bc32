// The reference path tracer against closed-form answers. Inside a closed sphere whose inner
// surface is diffuse with albedo ρ and emits Le, every camera ray sees L = Le Σ_{k=0..D} ρ^k
// with D the maximum number of scattering events (Le/(1−ρ) as D → ∞). furnace.gltf: ρ = 0.5,
// Le = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "integrator/path_tracer.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

std::string asset(const char* name) {
  return std::string(QUARTET_ASSETS_DIR) + "/scenes/" + name;
}

struct PixelStats {
  double mean = 0, stdErr = 0;  // mean over pixels of the pixel means, and its standard error
  double minimum = 1e30, maximum = -1e30;
};

// Pixels are independent (each has its own random streams) and, in the furnace, identically
// distributed, so the spread of pixel means over the image estimates the variance of one pixel
// mean, and the image mean has standard error s/√P.
PixelStats luminanceStats(const AccumulationFilm& film) {
  std::vector<float> rgb = film.meanRgb();
  const size_t n = film.pixelCount();
  PixelStats s;
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < n; ++i) {
    double v = (rgb[3 * i] + rgb[3 * i + 1] + rgb[3 * i + 2]) / 3.0;
    sum += v;
    sum2 += v * v;
    s.minimum = std::min(s.minimum, v);
    s.maximum = std::max(s.maximum, v);
  }
  s.mean = sum / n;
  double var = std::max(0.0, sum2 / n - s.mean * s.mean) * n / (n - 1);
  s.stdErr = std::sqrt(var / n);
  return s;
}

class FurnaceTest : public ::testing::TestWithParam<int> {};

TEST_P(FurnaceTest, MatchesTruncatedNeumannSeries) {
  const int maxDepth = GetParam();
  Scene scene = loadGltfScene(asset("furnace.gltf"));
  EmbreeBvh bvh(scene);
  PathTracerSettings s;
  s.width = s.height = 32;
  s.maxDepth = maxDepth;
  s.seed = 1234;
  PathTracer pt(scene, bvh, selectCamera(scene, "", nullptr), s);
  for (int i = 0; i < 16; ++i) pt.renderPass();

  const double rho = 0.5, le = 1.0;
  const double expected = le * (1.0 - std::pow(rho, maxDepth + 1)) / (1.0 - rho);
  PixelStats st = luminanceStats(pt.film());
  EXPECT_EQ(pt.stats().droppedNonFinite, 0u);
  if (maxDepth == 0) {
    // Emission seen directly: no randomness left in the value.
    EXPECT_NEAR(st.minimum, expected, 1e-5);
    EXPECT_NEAR(st.maximum, expected, 1e-5);
  } else {
    // 4 standard errors: a false failure has probability 6e-5 per case. The floor covers the
    // sphere's tessellation (flat triangles inside a unit sphere) — 0.2% of the mean.
    EXPECT_NEAR(st.mean, expected, 4.0 * st.stdErr + 2e-3 * expected)
        << "stdErr " << st.stdErr << " min " << st.minimum << " max " << st.maximum;
  }
}

INSTANTIATE_TEST_SUITE_P(Depths, FurnaceTest, ::testing::Values(0, 1, 2, 5, 64));

TEST(PathTracer, SameImageWhateverTheThreadCount) {
  Scene scene = loadGltfScene(asset("cornell-box.gltf"));
  EmbreeBvh bvh(scene);
  Camera camera = selectCamera(scene, "", nullptr);
  std::vector<float> images[2];
  for (int t = 0; t < 2; ++t) {
    PathTracerSettings s;
    s.width = 40;
    s.height = 24;  // not a multiple of the tile size: partial tiles too
    s.threads = t + 1;
    s.seed = 99;
    PathTracer pt(scene, bvh, camera, s);
    for (int i = 0; i < 3; ++i) pt.renderPass();
    images[t] = pt.film().meanRgb();
  }
  ASSERT_EQ(images[0].size(), images[1].size());
  EXPECT_EQ(std::memcmp(images[0].data(), images[1].data(), images[0].size() * sizeof(float)), 0);
}

TEST(PathTracer, DifferentSeedsGiveDifferentImages) {
  Scene scene = loadGltfScene(asset("cornell-box.gltf"));
  EmbreeBvh bvh(scene);
  Camera camera = selectCamera(scene, "", nullptr);
  std::vector<float> images[2];
  for (int k = 0; k < 2; ++k) {
    PathTracerSettings s;
    s.width = s.height = 16;
    s.seed = 5 + k;
    PathTracer pt(scene, bvh, camera, s);
    pt.renderPass();
    images[k] = pt.film().meanRgb();
  }
  EXPECT_NE(std::memcmp(images[0].data(), images[1].data(), images[0].size() * sizeof(float)), 0);
}

TEST(PathTracer, CornellBoxIsFiniteAndLit) {
  Scene scene = loadGltfScene(asset("cornell-box.gltf"));
  EmbreeBvh bvh(scene);
  PathTracerSettings s;
  s.width = s.height = 32;
  PathTracer pt(scene, bvh, selectCamera(scene, "", nullptr), s);
  for (int i = 0; i < 4; ++i) pt.renderPass();
  std::vector<float> rgb = pt.film().meanRgb();
  size_t lit = 0;
  for (float v : rgb) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.f);
    lit += v > 0.f;
  }
  EXPECT_GT(lit, rgb.size() * 9 / 10);  // the box is closed and lit: nearly every pixel sees light
  EXPECT_EQ(pt.stats().droppedNonFinite, 0u);
}

}  // namespace
}  // namespace quartet
