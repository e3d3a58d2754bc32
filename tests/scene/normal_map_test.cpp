// glTF normal textures (scene/normal_map.h): a texel's tangent-space normal reaches the shading
// frame along the triangle's own tangent (+u) and bitangent (−v, "up" in the image), scaled in
// x and y by normalTexture.scale, the right way round for mirrored texture coordinates too.
#include <gtest/gtest.h>

#include <cmath>

#include "gltf_builder.h"
#include "scene/embree_bvh.h"

namespace quartet {
namespace {

using json = nlohmann::json;

// A unit quad in z = 0 facing +z with the given corner uvs, and a 1 × 1 normal texture holding
// the tangent-space normal n (8 bits per channel).
Scene quadWithNormalMap(const std::vector<vec2>& uvs, vec3 n, double scale, const std::string& name,
                        const json& transform = nullptr) {
  test::GltfBuilder b = test::litBuilder();
  auto code = [](float v) { return static_cast<uint16_t>(std::lround((v + 1.f) * 0.5f * 255.f)); };
  const auto png = test::encodePng(1, 1, 3, 8, {code(n.x), code(n.y), code(n.z)});
  const int image = b.add("images", {{"uri", "data:image/png;base64," + test::base64Encode(png)}});
  const int texture = b.add("textures", {{"source", image}});
  json normal = {{"index", texture}, {"scale", scale}};
  if (!transform.is_null()) {
    normal["extensions"] = {{"KHR_texture_transform", transform}};
    b.useExtension("KHR_texture_transform");
  }
  const int material =
      b.addMaterial({{"normalTexture", normal}, {"pbrMetallicRoughness", {{"metallicFactor", 0}}}});
  const int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const int nrm = b.addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  const int uv = b.addVec2(uvs);
  const int idx = b.addIndicesU16({0, 1, 2, 0, 2, 3});
  b.addNode({{"mesh",
              b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, idx, material)}});
  test::rootsAll(b);
  return test::load(b, name);
}

vec3 shadingNormalAtCentre(const Scene& s) {
  const EmbreeBvh bvh(s);
  Ray ray;
  ray.o = vec3(0.3f, 0.6f, 1.f);
  ray.d = vec3(0.f, 0.f, -1.f);
  RayHit hit;
  EXPECT_TRUE(bvh.intersect(ray, &hit));
  return makeSurfaceHit(s, ray, hit).shading.n;
}

// glTF's v runs down the image: corners (0,0,0) … (0,1,0) get uvs (0,1), (1,1), (1,0), (0,0),
// so +u is +x and "up" in the image (−v) is +y.
const std::vector<vec2> kUpright = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
const std::vector<vec2> kMirroredU = {{1, 1}, {0, 1}, {0, 0}, {1, 0}};

TEST(NormalMap, TangentSpaceNormalFollowsTheTextureCoordinates) {
  const float a = 0.4f;
  const Scene alongU = quadWithNormalMap(kUpright, {std::sin(a), 0.f, std::cos(a)}, 1.0, "nm-u");
  EXPECT_TRUE(alongU.effects.has(Effect::NormalMaps));
  test::expectVecNear(shadingNormalAtCentre(alongU), {std::sin(a), 0.f, std::cos(a)}, 0.01f);
  const Scene alongV = quadWithNormalMap(kUpright, {0.f, std::sin(a), std::cos(a)}, 1.0, "nm-v");
  test::expectVecNear(shadingNormalAtCentre(alongV), {0.f, std::sin(a), std::cos(a)}, 0.01f);
  // Mirrored u: the tangent is −x, the bitangent still +y.
  const Scene mirrored =
      quadWithNormalMap(kMirroredU, {std::sin(a), 0.f, std::cos(a)}, 1.0, "nm-mirror");
  test::expectVecNear(shadingNormalAtCentre(mirrored), {-std::sin(a), 0.f, std::cos(a)}, 0.01f);
}

// KHR_texture_transform turns the map on the surface, and its normals with it: rotated by π/2
// (uv' = R·uv, u' = v = 1 − y, v' = −u = −x), the image's +x lies along −y on the quad, so a
// texel tilted towards the image's +x tilts the shading normal towards −y.
TEST(NormalMap, ATextureTransformTurnsTheTangentFrame) {
  const float a = 0.4f;
  const Scene s = quadWithNormalMap(kUpright, {std::sin(a), 0.f, std::cos(a)}, 1.0, "nm-rotated",
                                    {{"rotation", 1.5707963267948966}});
  ASSERT_TRUE(s.materials[s.triMaterial[0]].normalTexture.transformed);
  EXPECT_FALSE(test::hasWarningContaining(s, "tangent frame"));
  test::expectVecNear(shadingNormalAtCentre(s), {0.f, -std::sin(a), std::cos(a)}, 0.01f);
  // A mirroring scale (−1 in u) flips the tangent like mirrored texture coordinates do.
  const Scene flipped = quadWithNormalMap(kUpright, {std::sin(a), 0.f, std::cos(a)}, 1.0,
                                          "nm-flipped", {{"scale", {-1.0, 1.0}}});
  test::expectVecNear(shadingNormalAtCentre(flipped), {-std::sin(a), 0.f, std::cos(a)}, 0.01f);
}

TEST(NormalMap, ScaleMultipliesTheTangentComponents) {
  const float a = 0.6f;
  const Scene s = quadWithNormalMap(kUpright, {std::sin(a), 0.f, std::cos(a)}, 0.5, "nm-scale");
  const vec3 expected = glm::normalize(vec3(0.5f * std::sin(a), 0.f, std::cos(a)));
  test::expectVecNear(shadingNormalAtCentre(s), expected, 0.01f);
}

// A texel pointing below the surface would turn the shading normal to the back side: the
// interpolated normal is kept instead.
TEST(NormalMap, ANormalBelowTheSurfaceIsNotUsed) {
  const Scene s = quadWithNormalMap(kUpright, {0.f, 0.f, -1.f}, 1.0, "nm-below");
  test::expectVecNear(shadingNormalAtCentre(s), {0.f, 0.f, 1.f}, 1e-5f);
}

}  // namespace
}  // namespace quartet
