// The scenes in assets/scenes load cleanly and match what assets/README.md says about them.
#include <gtest/gtest.h>

#include <filesystem>

#include "gltf_builder.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

using Names = std::vector<std::string>;

struct ShippedScene {
  const char* file;
  size_t triangles;
  Names effects;
};

const ShippedScene kShipped[] = {
    {"cornell-box.gltf", 36, {"diffuse", "area-lights"}},
    {"cornell-spheres.gltf",
     4428,
     {"diffuse", "delta-reflection", "delta-refraction", "area-lights"}},
    {"door-ajar.gltf", 62, {"diffuse", "area-lights"}},
    {"caustic-glass.gltf",
     4006,
     {"diffuse", "delta-reflection", "delta-refraction", "area-lights"}},
    {"furnace.gltf", 3968, {"diffuse", "area-lights"}},
};

TEST(ShippedAssets, LoadWithoutWarnings) {
  for (const ShippedScene& shipped : kShipped) {
    const std::string path = std::string(QUARTET_ASSETS_DIR) + "/scenes/" + shipped.file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
    Scene s = loadGltfScene(path);
    EXPECT_EQ(s.triangles.size(), shipped.triangles) << shipped.file;
    EXPECT_EQ(s.effects.names(), shipped.effects) << shipped.file;
    EXPECT_TRUE(s.warnings.empty()) << shipped.file << ": " << s.warnings.front();
    EXPECT_TRUE(s.effects.ignoredExtensions.empty()) << shipped.file;
    ASSERT_EQ(s.cameras.size(), 1u) << shipped.file;
    EXPECT_EQ(s.cameras[0].name, "main") << shipped.file;
    EXPECT_GT(s.lightPower.total(), 0.0) << shipped.file;
  }
}

TEST(ShippedAssets, CornellBoxCameraAndLight) {
  const std::string path = std::string(QUARTET_ASSETS_DIR) + "/scenes/cornell-box.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  Scene s = loadGltfScene(path);
  const Camera& c = s.cameras.at(0);
  test::expectVecNear(c.position, {0.278f, 0.273f, -0.8f});
  test::expectVecNear(c.forward, {0, 0, 1});
  test::expectVecNear(c.up, {0, 1, 0});
  EXPECT_NEAR(c.yfov, 0.686046f, 1e-5f);
  // The 0.13 × 0.105 m light quad faces down with radiance (17, 13.6, 10.2).
  ASSERT_EQ(s.lights.size(), 2u);
  float area = 0.f;
  for (const Light& l : s.lights) {
    EXPECT_EQ(l.kind, LightKind::Area);
    test::expectVecNear(l.intensity, {17.f, 13.6f, 10.2f}, 1e-4f);
    const uvec3 t = s.triangles[l.triangle];
    vec3 n = glm::cross(s.positions[t.y] - s.positions[t.x], s.positions[t.z] - s.positions[t.x]);
    EXPECT_LT(n.y, 0.f);
    area += l.area;
  }
  EXPECT_NEAR(area, 0.13f * 0.105f, 1e-6f);
}

}  // namespace
}  // namespace quartet
