// The camera pass's direct term against the lead's path tracer limited to one scattering event
// (PathTracerSettings.maxDepth = 1: emission seen directly plus direct light at the first hit,
// NEE and BSDF sampling under MIS). The camera pass estimates the same quantity with NEE alone
// (no MIS), so the two must agree in expectation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "camera_test_util.h"
#include "integrator/path_tracer.h"
#include "scene/light_sampler.h"

namespace quartet {
namespace {

using test::LoadedScene;

struct PixelMoments {
  std::vector<double> sum, sum2;
  std::vector<double> imageMeans;  // one per iteration: the mean over masked pixels
  const std::vector<bool>& mask;
  PixelMoments(size_t n, const std::vector<bool>& m) : sum(n, 0.0), sum2(n, 0.0), mask(m) {}
  void addIteration(const std::vector<double>& values) {
    double image = 0.0;
    size_t count = 0;
    for (size_t j = 0; j < values.size(); ++j) {
      sum[j] += values[j];
      sum2[j] += values[j] * values[j];
      if (mask[j]) image += values[j], ++count;
    }
    imageMeans.push_back(image / count);
  }
  double count() const { return static_cast<double>(imageMeans.size()); }
  double mean(size_t j) const { return sum[j] / count(); }
  // Variance of the pixel's mean (sample variance / N).
  double varianceOfMean(size_t j) const {
    const double n = count(), m = mean(j);
    return std::max(0.0, (sum2[j] / n - m * m) * n / (n - 1)) / n;
  }
  double imageMean() const {
    double s = 0.0;
    for (double v : imageMeans) s += v;
    return s / count();
  }
  double imageMeanVariance() const {
    const double m = imageMean(), n = count();
    double s = 0.0;
    for (double v : imageMeans) s += (v - m) * (v - m);
    return s / (n - 1) / n;
  }
};

TEST(DirectLight, NextEventMatchesPathTracerAtDepthOne) {
  LoadedScene s("cornell-box.gltf");
  const int w = 32, h = 32, iterations = 160;
  const size_t n = static_cast<size_t>(w) * h;

  // The image-mean comparison leaves out pixels that can see the light: there the jitter over
  // the light's edge (0 or Le ≈ 14) swamps the noise of the direct-light estimate under test.
  // A pixel is left out when any pixel of its 3×3 neighbourhood sees an emitter at a corner or
  // its centre.
  std::vector<bool> seesLight(n, false), mask(n, true);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (vec2 o : {vec2(0.f), vec2(0.999f, 0.f), vec2(0.f, 0.999f), vec2(0.999f), vec2(0.5f)}) {
        const Ray ray = s.camera.generateRay(vec2((x + o.x) / w, (y + o.y) / h), 1.f);
        RayHit rh;
        if (s.bvh.intersect(ray, &rh) && s.scene.triLight[rh.triangle] >= 0)
          seesLight[static_cast<size_t>(y) * w + x] = true;
      }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = glm::clamp(x + dx, 0, w - 1), yy = glm::clamp(y + dy, 0, h - 1);
          if (seesLight[static_cast<size_t>(yy) * w + xx])
            mask[static_cast<size_t>(y) * w + x] = false;
        }

  PixelMoments camera(n, mask), tracer(n, mask);
  std::vector<double> values(n);
  {
    CameraPassSettings settings;
    settings.width = w;
    settings.height = h;
    settings.seed = 11;
    settings.maxDepth = 1;
    settings.directLight = DirectLight::NextEvent;
    tbb::task_arena arena(2);
    MeasurementPoints mp;
    for (int i = 0; i < iterations; ++i) {
      traceCameraPass(s.scene, s.bvh, s.camera, settings, i, arena, &mp);
      ASSERT_EQ(mp.counters.droppedNonFinite, 0u);
      for (size_t j = 0; j < n; ++j) values[j] = luminance(mp.direct[j]);
      camera.addIteration(values);
    }
  }
  {
    PathTracerSettings settings;
    settings.width = w;
    settings.height = h;
    settings.seed = 12;
    settings.maxDepth = 1;
    settings.threads = 2;
    PathTracer pt(s.scene, s.bvh, s.camera, settings);
    // The film keeps only sums: each pass's sample is recovered as the change of mean × count
    // (in double, from float means: ~1e-6 relative, far below the noise).
    std::vector<double> previous(n, 0.0);
    for (int i = 1; i <= iterations; ++i) {
      pt.renderPass();
      const std::vector<float> rgb = pt.film().meanRgb();
      for (size_t j = 0; j < n; ++j) {
        const double total = i * luminance(vec3(rgb[3 * j], rgb[3 * j + 1], rgb[3 * j + 2]));
        values[j] = total - previous[j];
        previous[j] = total;
      }
      tracer.addIteration(values);
    }
  }

  // Image mean (masked): the per-iteration image means are independent across iterations (fresh
  // streams), so their spread gives each estimator's standard error; the difference of two
  // independent means has variance σ_A²/N + σ_B²/N. Four standard errors: a false failure has
  // probability 6e-5.
  const double diff = camera.imageMean() - tracer.imageMean();
  const double se = std::sqrt(camera.imageMeanVariance() + tracer.imageMeanVariance());
  EXPECT_LT(std::fabs(diff), 4.0 * se)
      << "camera " << camera.imageMean() << " tracer " << tracer.imageMean() << " se " << se;
  EXPECT_GT(camera.imageMean(), 0.02);  // the test would be void on a black image

  // Per pixel: the same two-sample z statistic per pixel. 1024 pixels at |z| > 4.5 would give
  // 0.007 false alarms for Gaussian means; the variance estimates from 160 samples of skewed
  // values are rougher, so up to 1% of the pixels may exceed it. Pixels without variance in
  // either estimator (the light seen head-on) must agree to float precision.
  int outliers = 0;
  for (size_t j = 0; j < n; ++j) {
    const double v = camera.varianceOfMean(j) + tracer.varianceOfMean(j);
    const double d = camera.mean(j) - tracer.mean(j);
    if (v <= 1e-12) {
      EXPECT_NEAR(d, 0.0, 1e-4 * (1.0 + std::fabs(camera.mean(j)))) << j;
      continue;
    }
    outliers += std::fabs(d) > 4.5 * std::sqrt(v);
  }
  EXPECT_LE(outliers, static_cast<int>(n / 100)) << outliers << " pixels outside 4.5 sigma";
}

// In Photons mode the camera pass adds only emission: the light's radiance where x_j lies on
// its front face, nothing elsewhere.
TEST(DirectLight, PhotonModeAddsEmissionOnly) {
  LoadedScene s("cornell-box.gltf");
  CameraPassSettings settings;
  settings.width = settings.height = 32;
  settings.directLight = DirectLight::Photons;
  const MeasurementPoints mp = test::runPass(s, settings, 0);
  int onLight = 0;
  for (size_t j = 0; j < mp.size(); ++j) {
    const test::PointRecord m = test::pointRecord(mp, j);
    if (!m.valid) {
      EXPECT_EQ(mp.direct[j], vec3(0.f));  // escaped past the box's front edge
      continue;
    }
    // The point keeps its material, not its triangle: the box's one light material has one
    // untextured emission, so any of its emitting triangles stands for x_j's.
    SurfaceHit hit;
    hit.ng = m.ng;
    hit.light = -1;
    for (size_t t = 0; t < s.scene.triangles.size() && hit.light < 0; ++t)
      if (s.scene.triMaterial[t] == m.material) hit.light = s.scene.triLight[t];
    const vec3 le = areaLightLe(s.scene, hit, m.wo);
    EXPECT_EQ(mp.direct[j], le) << j;
    onLight += !isBlack(le);
  }
  EXPECT_GT(onLight, 0);
}

}  // namespace
}  // namespace quartet
