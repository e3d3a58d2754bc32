// alphaMode MASK: where baseColorFactor.a × the base colour texture's alpha is below
// alphaCutoff the surface is not there — closest-hit rays go on to what is behind it and shadow
// rays pass — on every ray type, because one Embree filter decides. BLEND stays opaque, said once.
#include <gtest/gtest.h>

#include "gltf_builder.h"
#include "scene/embree_bvh.h"

namespace quartet {
namespace {

using json = nlohmann::json;

// A unit quad in z = 0 with uv = (x, y), and a second opaque quad behind it at z = −1.
Scene maskedQuads(const json& frontMaterial, test::GltfBuilder b, const std::string& name) {
  const int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const int nrm = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  const int uv = b.addVec2({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const int idx = b.addIndicesU16({0, 1, 2, 0, 2, 3});
  const int front = b.addMaterial(frontMaterial);
  const int back = b.addMaterial({{"name", "back"}});
  const int frontMesh =
      b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, idx, front);
  const int backMesh = b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}}, idx, back);
  b.addNode({{"mesh", frontMesh}});
  b.addNode({{"mesh", backMesh}, {"translation", {0, 0, -1}}});
  test::rootsAll(b);
  return test::load(b, name);
}

// 2 × 1 RGBA texture: the left texel transparent (alpha 0), the right opaque.
int halfTransparentTexture(test::GltfBuilder& b) {
  const std::vector<uint8_t> png = test::encodePng(2, 1, 4, 8, {255, 0, 0, 0, 0, 255, 0, 255});
  const int image = b.add("images", {{"uri", "data:image/png;base64," + test::base64Encode(png)}});
  const int sampler = b.add("samplers", {{"magFilter", 9728}, {"minFilter", 9728}});
  return b.add("textures", {{"source", image}, {"sampler", sampler}});
}

// Which quad a ray down −z at (x, y) hits first: 0 front, −1 back, +∞ nothing.
float firstHitZ(const EmbreeBvh& bvh, float x, float y) {
  RayHit h;
  if (!bvh.intersect(Ray{vec3(x, y, 5), vec3(0, 0, -1)}, &h)) return kInfinity;
  return 5.f - h.t;
}

TEST(AlphaMask, CutOutTexelsLetRaysThroughEveryQuery) {
  test::GltfBuilder b = test::litBuilder();
  const int tex = halfTransparentTexture(b);
  const Scene s = maskedQuads({{"name", "leaf"},
                               {"alphaMode", "MASK"},
                               {"alphaCutoff", 0.5},
                               {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}},
                              b, "alpha-mask");
  EXPECT_TRUE(s.effects.has(Effect::AlphaMask));
  EXPECT_FALSE(test::hasWarningContaining(s, "alphaMode"));
  const Material& leaf = s.materials[s.triMaterial[0]];
  EXPECT_TRUE(leaf.alphaMask);
  EXPECT_FLOAT_EQ(leaf.alphaCutoff, 0.5f);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].alpha.size(), 2u) << "the alpha channel is kept";
  const EmbreeBvh bvh(s);
  // Bilinear alpha crosses the cutoff half-way between the texel centres (u = 0.5).
  EXPECT_NEAR(firstHitZ(bvh, 0.2f, 0.5f), -1.f, 1e-4f) << "through the cut-out";
  EXPECT_NEAR(firstHitZ(bvh, 0.8f, 0.5f), 0.f, 1e-4f) << "stopped by the opaque half";
  // A shadow ray from behind through each half.
  EXPECT_FALSE(bvh.occluded(Ray{vec3(0.2f, 0.5f, -0.5f), vec3(0, 0, 1), 0.f, 5.f}));
  EXPECT_TRUE(bvh.occluded(Ray{vec3(0.8f, 0.5f, -0.5f), vec3(0, 0, 1), 0.f, 5.f}));
}

TEST(AlphaMask, FactorAloneBelowTheCutoffRemovesTheSurface) {
  const Scene s = maskedQuads(
      {{"alphaMode", "MASK"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.3}}}}},
      test::litBuilder(), "alpha-factor");
  const EmbreeBvh bvh(s);
  EXPECT_NEAR(firstHitZ(bvh, 0.5f, 0.5f), -1.f, 1e-4f);  // default cutoff 0.5 > 0.3
}

TEST(AlphaMask, OpaqueAndBlendKeepTheSurfaceAndPayNothing) {
  test::GltfBuilder b = test::litBuilder();
  const int tex = halfTransparentTexture(b);
  const Scene s = maskedQuads(
      {{"alphaMode", "BLEND"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}},
      b, "alpha-blend");
  EXPECT_FALSE(s.effects.has(Effect::AlphaMask));
  EXPECT_TRUE(test::hasWarningContaining(s, "alphaMode BLEND is not supported"));
  const EmbreeBvh bvh(s);
  EXPECT_NEAR(firstHitZ(bvh, 0.2f, 0.5f), 0.f, 1e-4f);
}

// A masked quad drawn twice is a prototype with two instances (scene/instances.h): the filter
// maps each instance's primitive to its triangle and cuts the same texels, also where the second
// instance mirrors the quad (x → 3 − x: its transparent half lands on the right).
TEST(AlphaMask, InstancesOfAMaskedMeshCutTheSameTexels) {
  test::GltfBuilder b = test::litBuilder();
  const int tex = halfTransparentTexture(b);
  const int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const int uv = b.addVec2({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const int idx = b.addIndicesU16({0, 1, 2, 0, 2, 3});
  const int leaf = b.addMaterial(
      {{"alphaMode", "MASK"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", tex}}}}}});
  const int mesh = b.addMesh({{"POSITION", pos}, {"TEXCOORD_0", uv}}, idx, leaf);
  b.addNode({{"mesh", mesh}});
  b.addNode({{"mesh", mesh}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1}}});
  // An opaque quad drawn once comes first in Scene::triangles, so the prototype's triangles do
  // not start at 0 and a filter that forgot its offset would read the opaque material.
  b.addNode({{"mesh", b.addQuadMesh()}, {"translation", {10, 10, 0}}});
  test::rootsAll(b);
  const Scene s = test::load(b, "alpha-instances");
  ASSERT_EQ(s.instances.size(), 2u);
  ASSERT_EQ(s.meshes[0].firstTriangle, 2u);
  const EmbreeBvh bvh(s);
  EXPECT_EQ(firstHitZ(bvh, 0.25f, 0.5f), kInfinity);  // first copy: left half cut out
  EXPECT_NEAR(firstHitZ(bvh, 0.75f, 0.5f), 0.f, 1e-5f);
  EXPECT_NEAR(firstHitZ(bvh, 2.25f, 0.5f), 0.f, 1e-5f);  // mirrored copy: u = 0.75, kept
  EXPECT_EQ(firstHitZ(bvh, 2.75f, 0.5f), kInfinity);     // u = 0.25, cut out
  EXPECT_TRUE(bvh.occluded(Ray{vec3(2.25f, 0.5f, 5), vec3(0, 0, -1), 0.f, 10.f}));
  EXPECT_FALSE(bvh.occluded(Ray{vec3(2.75f, 0.5f, 5), vec3(0, 0, -1), 0.f, 10.f}));
}

}  // namespace
}  // namespace quartet
