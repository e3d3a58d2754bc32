// Light sampling: every sampler's density against closed forms. Monte Carlo checks use fixed
// seeds and a tolerance of 4 standard errors estimated from the samples themselves (a false
// failure has probability ~6e-5 per check).
#include <gtest/gtest.h>

#include <cmath>

#include "sampling/rng.h"
#include "scene/light_sampler.h"

namespace quartet {
namespace {

struct MeanEstimate {
  double sum = 0, sum2 = 0;
  size_t n = 0;
  void add(double v) { sum += v, sum2 += v * v, ++n; }
  double mean() const { return sum / n; }
  double stdErr() const { return std::sqrt(std::max(0.0, sum2 / n - mean() * mean()) / n); }
};

// Two emissive triangles of different size and radiance, facing −y, above the origin.
Scene twoTriangleLights() {
  Scene s;
  s.path = "two-lights";
  s.positions = {{-1, 2, -1}, {1, 2, -1}, {-1, 2, 1}, {2, 3, 0}, {3, 3, 0}, {2, 3, 0.5f}};
  s.normals.assign(6, vec3(0, -1, 0));
  s.uv0.assign(6, vec2(0));
  s.uv1.assign(6, vec2(0));
  // Winding chosen so cross(p1−p0, p2−p0) points down (−y), the emitting side.
  s.triangles = {uvec3(0, 1, 2), uvec3(3, 4, 5)};
  Material m;
  m.kind = MaterialKind::Diffuse;
  s.materials = {m};
  s.triMaterial = {0, 0};
  s.triLight = {0, 1};
  std::vector<float> power;
  for (uint32_t t = 0; t < 2; ++t) {
    Light l;
    l.kind = LightKind::Area;
    l.triangle = t;
    const uvec3 tri = s.triangles[t];
    l.area = 0.5f * glm::length(glm::cross(s.positions[tri.y] - s.positions[tri.x],
                                           s.positions[tri.z] - s.positions[tri.x]));
    l.intensity = t == 0 ? vec3(1.f, 2.f, 3.f) : vec3(10.f);
    l.power = luminance(l.intensity) * l.area * kPi;
    s.lights.push_back(l);
    power.push_back(l.power);
  }
  s.lightPower = Distribution1D(power);
  for (vec3 p : s.positions) s.bounds.extend(p);
  return s;
}

// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double triangleSolidAngle(dvec3 a, dvec3 b, dvec3 c) {
  double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
  double num = glm::dot(a, glm::cross(b, c));
  double den = la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
  return std::fabs(2.0 * std::atan2(num, den));
}

TEST(AreaLightLi, InversePdfIntegratesToTheSolidAngleOfEachLight) {
  Scene s = twoTriangleLights();
  const vec3 ref(0.2f, 0.f, 0.1f);
  // E[1/pdf_sa] over samples = Σ_l Ω_l, since pdf_sa includes the light choice.
  MeanEstimate est;
  Rng rng(1);
  for (int i = 0; i < 200000; ++i) {
    LightLiSample ls;
    bool ok = sampleLightLi(s, ref, rng.uniform(), vec2{rng.uniform(), rng.uniform()}, &ls);
    est.add(ok ? 1.0 / ls.pdf : 0.0);
  }
  double omega = 0;
  for (const uvec3 t : s.triangles)
    omega += triangleSolidAngle(dvec3(s.positions[t.x] - ref), dvec3(s.positions[t.y] - ref),
                                dvec3(s.positions[t.z] - ref));
  EXPECT_NEAR(est.mean(), omega, 4 * est.stdErr()) << "stdErr " << est.stdErr();
}

TEST(AreaLightLi, PdfFunctionMatchesTheSampler) {
  Scene s = twoTriangleLights();
  const vec3 ref(-0.3f, 0.5f, 0.2f);
  Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    LightLiSample ls;
    ASSERT_TRUE(sampleLightLi(s, ref, rng.uniform(), vec2{rng.uniform(), rng.uniform()}, &ls));
    // Which light was hit: the sampler's point lies on one of the two planes.
    int light = std::fabs(ls.pLight.y - 2.f) < 1e-4f ? 0 : 1;
    SurfaceHit hit;
    hit.light = light;
    hit.triangle = s.lights[light].triangle;
    hit.p = ls.pLight;
    hit.ng = vec3(0, -1, 0);
    float pdf = areaLightLiPdf(s, hit, ref);
    EXPECT_NEAR(pdf, ls.pdf, 1e-4f * ls.pdf);
    EXPECT_FALSE(ls.delta);
  }
}

TEST(AreaLightLi, BackFaceIsDark) {
  Scene s = twoTriangleLights();
  Rng rng(3);
  LightLiSample ls;
  for (int i = 0; i < 100; ++i)
    EXPECT_FALSE(sampleLightLi(s, vec3(0, 10, 0), 0.1f, vec2{rng.uniform(), rng.uniform()}, &ls));
}

TEST(AreaLightLe, ThroughputAveragesToTotalPowerAndDirectionsAreCosineDistributed) {
  Scene s = twoTriangleLights();
  // E[β] = Σ_l Le_l π A_l per channel; E[cos θ] = 2/3 for a cosine-weighted hemisphere.
  MeanEstimate beta[3], cosine, choseSecond;
  Rng rng(4);
  for (int i = 0; i < 200000; ++i) {
    LightLeSample le;
    ASSERT_TRUE(sampleLightLe(s, rng.uniform(), vec2{rng.uniform(), rng.uniform()},
                              vec2{rng.uniform(), rng.uniform()}, &le));
    for (int c = 0; c < 3; ++c) beta[c].add(le.beta[c]);
    cosine.add(glm::dot(le.dir, le.n));
    choseSecond.add(le.light == 1);
    EXPECT_NEAR(glm::dot(le.n, vec3(0, -1, 0)), 1.f, 1e-5f);
  }
  for (int c = 0; c < 3; ++c) {
    double expected = 0;
    for (const Light& l : s.lights) expected += l.intensity[c] * kPi * l.area;
    EXPECT_NEAR(beta[c].mean(), expected, 4 * beta[c].stdErr() + 1e-9) << "channel " << c;
  }
  EXPECT_NEAR(cosine.mean(), 2.0 / 3.0, 4 * cosine.stdErr());
  const double p1 = s.lights[1].power / (s.lights[0].power + s.lights[1].power);
  EXPECT_NEAR(choseSecond.mean(), p1, 4 * choseSecond.stdErr());
}

Scene singlePunctual(LightKind kind) {
  Scene s;
  s.path = "punctual";
  s.positions = {{-5, -5, -5}, {5, 5, 5}};
  s.bounds.extend(s.positions[0]);
  s.bounds.extend(s.positions[1]);
  Light l;
  l.kind = kind;
  l.position = vec3(0, 1, 0);
  l.direction = vec3(0, -1, 0);
  l.intensity = vec3(2.f, 4.f, 8.f);
  l.cosInner = std::cos(0.3f);
  l.cosOuter = std::cos(0.6f);
  l.power = 1.f;
  s.lights = {l};
  std::vector<float> w{1.f};
  s.lightPower = Distribution1D(w);
  return s;
}

TEST(PunctualLights, PointLightFollowsInverseSquareAndEmitsFourPiI) {
  Scene s = singlePunctual(LightKind::Point);
  LightLiSample ls;
  ASSERT_TRUE(sampleLightLi(s, vec3(0, -2, 0), 0.5f, vec2(0.5f), &ls));
  EXPECT_TRUE(ls.delta);
  EXPECT_FLOAT_EQ(ls.pdf, 1.f);
  EXPECT_NEAR(ls.Li.g, 4.f / 9.f, 1e-6f);
  EXPECT_NEAR(ls.wi.y, 1.f, 1e-6f);
  LightLeSample le;
  Rng rng(5);
  MeanEstimate dirY;
  for (int i = 0; i < 20000; ++i) {
    ASSERT_TRUE(sampleLightLe(s, rng.uniform(), vec2{rng.uniform(), rng.uniform()},
                              vec2{rng.uniform(), rng.uniform()}, &le));
    EXPECT_NEAR(le.beta.b, 8.f * 4.f * kPi, 1e-3f);
    dirY.add(le.dir.y);
  }
  EXPECT_NEAR(dirY.mean(), 0.0, 4 * dirY.stdErr());  // uniform over the sphere
}

TEST(PunctualLights, SpotLightFalloffAndEmittedPower) {
  Scene s = singlePunctual(LightKind::Spot);
  const Light& l = s.lights[0];
  EXPECT_FLOAT_EQ(spotFalloff(l, vec3(0, -1, 0)), 1.f);
  EXPECT_FLOAT_EQ(spotFalloff(l, glm::normalize(vec3(1, -0.1f, 0))), 0.f);
  LightLiSample ls;
  ASSERT_TRUE(sampleLightLi(s, vec3(0, -1, 0), 0.5f, vec2(0.5f), &ls));
  EXPECT_NEAR(ls.Li.r, 2.f / 4.f, 1e-6f);
  // E[β] = ∫ I·falloff dω = 2π I ∫ falloff(θ) sin θ dθ, by a fine midpoint rule.
  double integral = 0;
  const int steps = 200000;
  for (int i = 0; i < steps; ++i) {
    double theta = (i + 0.5) * (0.6 / steps);
    vec3 w(std::sin(theta), -std::cos(theta), 0);
    integral += spotFalloff(l, w) * std::sin(theta) * (0.6 / steps);
  }
  integral *= 2 * kPi * l.intensity.r;
  MeanEstimate beta;
  Rng rng(6);
  for (int i = 0; i < 200000; ++i) {
    LightLeSample le;
    ASSERT_TRUE(sampleLightLe(s, rng.uniform(), vec2{rng.uniform(), rng.uniform()},
                              vec2{rng.uniform(), rng.uniform()}, &le));
    ASSERT_GE(glm::dot(le.dir, l.direction), l.cosOuter - 1e-5f);
    beta.add(le.beta.r);
  }
  EXPECT_NEAR(beta.mean(), integral, 4 * beta.stdErr() + 1e-4 * integral);
}

TEST(PunctualLights, DirectionalLightCoversTheSceneWithItsIrradiance) {
  Scene s = singlePunctual(LightKind::Directional);
  LightLiSample ls;
  ASSERT_TRUE(sampleLightLi(s, vec3(1, 0, 2), 0.5f, vec2(0.5f), &ls));
  EXPECT_TRUE(ls.delta);
  EXPECT_NEAR(ls.wi.y, 1.f, 1e-6f);
  EXPECT_FLOAT_EQ(ls.Li.b, 8.f);
  EXPECT_GT(ls.pLight.y, 5.f);  // the shadow ray must reach past the scene's bounds
  // Emission: a disc of the bounding radius R upstream; β = E·πR², positions within R of the axis.
  const float radius = 0.5f * glm::length(s.bounds.diagonal());
  Rng rng(7);
  for (int i = 0; i < 1000; ++i) {
    LightLeSample le;
    ASSERT_TRUE(sampleLightLe(s, rng.uniform(), vec2{rng.uniform(), rng.uniform()},
                              vec2{rng.uniform(), rng.uniform()}, &le));
    EXPECT_NEAR(le.beta.b, 8.f * kPi * radius * radius, 1e-3f * le.beta.b);
    EXPECT_GE(le.p.y, radius * 0.999f);
    EXPECT_LE(glm::length(vec2(le.p.x, le.p.z)), radius * 1.0001f);
  }
}

}  // namespace
}  // namespace quartet
