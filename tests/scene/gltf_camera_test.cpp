// glTF cameras → Scene::cameras.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_builder.h"

namespace quartet {
namespace {

using test::expectVecNear;
using json = nlohmann::json;

json perspective(const std::string& name, double yfov, double aspect = 0.0) {
  json p = {{"yfov", yfov}, {"znear", 0.05}};
  if (aspect > 0.0) p["aspectRatio"] = aspect;
  json c = {{"type", "perspective"}, {"perspective", p}};
  if (!name.empty()) c["name"] = name;
  return c;
}

TEST(GltfCamera, NoCameras) {
  test::GltfBuilder b = test::litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  test::rootsAll(b);
  EXPECT_TRUE(test::load(b, "cam-none").cameras.empty());
}

TEST(GltfCamera, PoseFovAndNamesInNodeOrder) {
  test::GltfBuilder b = test::litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  int named = b.add("cameras", perspective("wide", 1.2, 1.5));
  int unnamed = b.add("cameras", perspective("", 0.5));
  // Node 2: translated, no rotation → looks down −z. Node 4 (child of node 3): turned 90° about
  // +y, so local −z becomes world −x; parent translation (0, 10, 0) applies.
  b.addNode({{"camera", named}, {"translation", {1, 2, 3}}});
  const double h = std::sqrt(0.5);
  int child = 4;
  b.addNode({{"children", {child}}, {"translation", {0, 10, 0}}});
  b.addNode({{"camera", unnamed}, {"name", "side node"}, {"rotation", {0, h, 0, h}}});
  b.setScene({0, 1, 3, 2});  // scene order differs from node order
  Scene s = test::load(b, "cam-pose");
  ASSERT_EQ(s.cameras.size(), 2u);

  const Camera& a = s.cameras[0];
  EXPECT_EQ(a.name, "wide");
  expectVecNear(a.position, {1, 2, 3});
  expectVecNear(a.forward, {0, 0, -1});
  expectVecNear(a.up, {0, 1, 0});
  expectVecNear(a.right, {1, 0, 0});
  EXPECT_FLOAT_EQ(a.yfov, 1.2f);
  EXPECT_FLOAT_EQ(a.aspectRatio, 1.5f);
  EXPECT_FLOAT_EQ(a.znear, 0.05f);

  const Camera& c = s.cameras[1];
  EXPECT_EQ(c.name, "side node");  // camera unnamed → node name
  expectVecNear(c.position, {0, 10, 0});
  expectVecNear(c.forward, {-1, 0, 0});
  expectVecNear(c.up, {0, 1, 0});
  expectVecNear(c.right, {0, 0, -1});
  EXPECT_FLOAT_EQ(c.yfov, 0.5f);
  EXPECT_FLOAT_EQ(c.aspectRatio, 0.f);
}

TEST(GltfCamera, ScaledNodeGivesOrthonormalFrame) {
  test::GltfBuilder b = test::litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  b.addNode({{"camera", b.add("cameras", perspective("s", 0.8))}, {"scale", {3, 0.5, 7}}});
  test::rootsAll(b);
  Scene s = test::load(b, "cam-scale");
  ASSERT_EQ(s.cameras.size(), 1u);
  expectVecNear(s.cameras[0].forward, {0, 0, -1});
  expectVecNear(s.cameras[0].up, {0, 1, 0});
  EXPECT_NEAR(glm::length(s.cameras[0].right), 1.f, 1e-6f);
}

TEST(GltfCamera, OrthographicIsSkippedWithWarning) {
  test::GltfBuilder b = test::litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  json ortho = {{"type", "orthographic"},
                {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
  b.addNode({{"camera", b.add("cameras", ortho)}});
  b.addNode({{"camera", b.add("cameras", perspective("p", 0.8))}});
  test::rootsAll(b);
  Scene s = test::load(b, "cam-ortho");
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].name, "p");
  EXPECT_TRUE(test::hasWarningContaining(s, "orthographic"));
}

}  // namespace
}  // namespace quartet
