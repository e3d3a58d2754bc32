// Emitters: emissive triangles as area lights, KHR_lights_punctual lights, the power pmf.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_builder.h"

namespace quartet {
namespace {

using json = nlohmann::json;
using test::expectVecNear;

TEST(GltfLights, EmissiveTrianglesBecomeAreaLights) {
  test::GltfBuilder b;  // no punctual light: the quad must light the scene
  int lamp = b.addMaterial(
      {{"emissiveFactor", {1, 0.5, 0.25}},
       {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}});
  b.addNode({{"mesh", b.addQuadMesh(lamp)}, {"scale", {2, 3, 1}}});  // area 6 in two halves
  b.addNode({{"mesh", b.addQuadMesh()}, {"translation", {0, 0, -1}}});
  test::rootsAll(b);
  Scene s = test::load(b, "area");
  ASSERT_EQ(s.lights.size(), 2u);
  const vec3 radiance(4.f, 2.f, 1.f);
  for (size_t i = 0; i < 2; ++i) {
    const Light& l = s.lights[i];
    EXPECT_EQ(l.kind, LightKind::Area);
    EXPECT_FLOAT_EQ(l.area, 3.f);
    expectVecNear(l.intensity, radiance);
    // Φ = π·A·lum(L) for a one-sided Lambertian emitter.
    EXPECT_NEAR(l.power, kPi * 3.f * luminance(radiance), 1e-4f);
    EXPECT_EQ(s.triLight[l.triangle], static_cast<int32_t>(i));
  }
  EXPECT_EQ(s.triLight[2], -1);
  EXPECT_EQ(s.triLight[3], -1);
  EXPECT_EQ(s.lightPower.size(), 2u);
  EXPECT_NEAR(s.lightPower.pmf(0), 0.5f, 1e-6f);
  EXPECT_TRUE(s.effects.has(Effect::AreaLights));
}

TEST(GltfLights, EmissiveTextureAverageScalesPower) {
  test::GltfBuilder b;
  // 2×1 RGB texture: white and black → average 0.5 grey.
  auto png = test::encodePng(2, 1, 3, 8, {255, 255, 255, 0, 0, 0});
  int image = b.add("images", {{"uri", "data:image/png;base64," + test::base64Encode(png)}});
  int tex = b.add("textures", {{"source", image}});
  int lamp = b.addMaterial({{"emissiveFactor", {2, 2, 2}}, {"emissiveTexture", {{"index", tex}}}});
  b.addNode({{"mesh", b.addQuadMesh(lamp)}});
  test::rootsAll(b);
  Scene s = test::load(b, "emissive-texture");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_NEAR(s.lights[0].power, kPi * 0.5f * 2.f * 0.5f, 1e-5f);
  expectVecNear(s.lights[0].intensity, vec3(2.f));
  EXPECT_TRUE(s.effects.has(Effect::EmissiveTextures));
}

TEST(GltfLights, PunctualLightValues) {
  test::GltfBuilder b;
  b.addNode({{"mesh", b.addQuadMesh()}, {"scale", {2, 2, 2}}});  // bounds diagonal 2√2
  b.addPunctualLight({{"type", "point"}, {"color", {1, 0.5, 0}}, {"intensity", 10}},
                     {{"translation", {1, 2, 3}}});
  // Spot turned +90° about x, (x, y, z) → (x, −z, y): its local −z shines along world +y.
  const double h = std::sqrt(0.5);
  b.addPunctualLight({{"type", "spot"},
                      {"intensity", 2},
                      {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
                     {{"translation", {0, -1, 0}}, {"rotation", {h, 0, 0, h}}});
  b.addPunctualLight({{"type", "directional"}, {"color", {0.5, 0.5, 0.5}}, {"intensity", 3}},
                     json::object());
  test::rootsAll(b);
  Scene s = test::load(b, "punctual");
  ASSERT_EQ(s.lights.size(), 3u);

  // Candela and lux become W/sr and W/m² at 683 lm/W (scene/light.h).
  const float k = 1.f / 683.f;
  const Light& point = s.lights[0];
  EXPECT_EQ(point.kind, LightKind::Point);
  expectVecNear(point.position, {1, 2, 3});
  expectVecNear(point.intensity, vec3(10, 5, 0) * k);
  EXPECT_NEAR(point.power, 4.f * kPi * luminance(vec3(10, 5, 0) * k), 1e-6f);

  const Light& spot = s.lights[1];
  EXPECT_EQ(spot.kind, LightKind::Spot);
  expectVecNear(spot.position, {0, -1, 0});
  expectVecNear(spot.direction, {0, 1, 0});
  EXPECT_NEAR(spot.cosInner, std::cos(0.2f), 1e-6f);
  EXPECT_NEAR(spot.cosOuter, std::cos(0.6f), 1e-6f);
  const float spotPower =
      2.f * kPi * luminance(vec3(2.f) * k) * (1.f - 0.5f * (std::cos(0.2f) + std::cos(0.6f)));
  EXPECT_NEAR(spot.power, spotPower, 1e-8f);

  const Light& sun = s.lights[2];
  EXPECT_EQ(sun.kind, LightKind::Directional);
  expectVecNear(sun.direction, {0, 0, -1});
  expectVecNear(sun.intensity, vec3(1.5f) * k);
  // Bounding sphere of the 2×2 quad: R = √2.
  EXPECT_NEAR(sun.power, kPi * 2.f * 1.5f * k, 1e-6f);

  const double total = point.power + spot.power + sun.power;
  EXPECT_NEAR(s.lightPower.pmf(0), point.power / total, 1e-6);
  EXPECT_NEAR(s.lightPower.pmf(2), sun.power / total, 1e-6);
  EXPECT_TRUE(s.effects.has(Effect::PointLights));
  EXPECT_TRUE(s.effects.has(Effect::SpotLights));
  EXPECT_TRUE(s.effects.has(Effect::DirectionalLights));
  EXPECT_FALSE(s.effects.has(Effect::AreaLights));
}

// What Blender 3.4's glTF exporter writes (io_scene_gltf2, lighting mode "Standard"): a point
// or spot light of P watts as P·683/(4π) cd, a sun of S W/m² as S·683 lux. Read back, the point
// light emits P watts in all (Cycles' point lamp: intensity P/(4π) W/sr) and the sun S W/m².
TEST(GltfLights, BlenderWattsRoundTrip) {
  test::GltfBuilder b;
  b.addNode({{"mesh", b.addQuadMesh()}});
  const double watts = 200.0, sun = 3.0;
  b.addPunctualLight({{"type", "point"}, {"intensity", watts * 683.0 / (4.0 * M_PI)}},
                     json::object());
  b.addPunctualLight({{"type", "spot"},
                      {"intensity", watts * 683.0 / (4.0 * M_PI)},
                      {"spot", {{"outerConeAngle", 0.5}}}},
                     json::object());
  b.addPunctualLight({{"type", "directional"}, {"intensity", sun * 683.0}}, json::object());
  test::rootsAll(b);
  Scene s = test::load(b, "blender-watts");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_NEAR(s.lights[0].power, watts, 1e-3 * watts);
  expectVecNear(s.lights[0].intensity, vec3(float(watts / (4.0 * M_PI))));
  expectVecNear(s.lights[1].intensity, vec3(float(watts / (4.0 * M_PI))));
  expectVecNear(s.lights[2].intensity, vec3(float(sun)));
}

TEST(GltfLights, DefaultsAndRangeWarning) {
  test::GltfBuilder b;
  b.addNode({{"mesh", b.addQuadMesh()}});
  b.addPunctualLight({{"type", "spot"}, {"range", 5}, {"spot", json::object()}}, json::object());
  test::rootsAll(b);
  Scene s = test::load(b, "light-defaults");
  ASSERT_EQ(s.lights.size(), 1u);
  // KHR_lights_punctual defaults: colour white, intensity 1 cd, inner 0, outer π/4.
  expectVecNear(s.lights[0].intensity, vec3(1.f / 683.f));
  EXPECT_FLOAT_EQ(s.lights[0].cosInner, 1.f);
  EXPECT_NEAR(s.lights[0].cosOuter, std::cos(kPi / 4.f), 1e-6f);
  EXPECT_TRUE(test::hasWarningContaining(s, "range is ignored"));
}

TEST(GltfLights, NestedLightNodeUsesWorldMatrix) {
  test::GltfBuilder b;
  b.addNode({{"mesh", b.addQuadMesh()}});
  int light = b.addPunctualLight({{"type", "point"}}, {{"translation", {1, 0, 0}}});
  int parent = b.addNode({{"children", {light}}, {"translation", {0, 5, 0}}, {"scale", {2, 2, 2}}});
  b.setScene({0, parent});
  Scene s = test::load(b, "light-nested");
  ASSERT_EQ(s.lights.size(), 1u);
  expectVecNear(s.lights[0].position, {2, 5, 0});
}

TEST(GltfLights, BackFacingEmitterStillCountsOnce) {
  // Emission is one-sided, so a double-sided emissive quad gives one light per triangle and a
  // warning, not two.
  test::GltfBuilder b;
  int lamp = b.addMaterial({{"emissiveFactor", {1, 1, 1}}, {"doubleSided", true}});
  b.addNode({{"mesh", b.addQuadMesh(lamp)}});
  test::rootsAll(b);
  Scene s = test::load(b, "double-sided-lamp");
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_TRUE(test::hasWarningContaining(s, "one-sided"));
}

}  // namespace
}  // namespace quartet
