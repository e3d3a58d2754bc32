// KHR_mesh_quantization: integer positions, normals and texture coordinates are read as the
// floats they stand for (normalized: c / (2^(n−1) − 1) signed, c / (2^n − 1) unsigned; otherwise
// the integer itself, scaled back by the node's transform), and refused where the extension does
// not allow them or the file does not declare it.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "gltf_builder.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

using test::GltfBuilder;

constexpr int kByte = 5120;
constexpr int kShort = 5122;

// One triangle with int16 positions (unnormalized, scaled by the node's 1/1000), int16
// normalized normals and uint16 unnormalized texture coordinates, each element padded to 4 bytes.
GltfBuilder quantizedTriangle(bool declare, int normalType = kShort) {
  GltfBuilder b = test::litBuilder();
  const int16_t pos[] = {0, 0, 0, 0, 1000, 0, 0, 0, 0, 2000, 0, 0};  // xyz + pad, per vertex
  const int p = b.addAccessor(b.addBufferView(pos, sizeof pos, 8), kShort, 3, "VEC3");
  b.doc["accessors"][p]["min"] = {0, 0, 0};
  b.doc["accessors"][p]["max"] = {1000, 2000, 0};
  const int16_t nrmShort[] = {0, 0, 32767, 0, 0, 0, 32767, 0, 0, 0, 32767, 0};
  const int8_t nrmByte[] = {0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0};
  const int n = normalType == kShort ? b.addAccessor(b.addBufferView(nrmShort, sizeof nrmShort, 8),
                                                     kShort, 3, "VEC3", 0, true)
                                     : b.addAccessor(b.addBufferView(nrmByte, sizeof nrmByte, 4),
                                                     normalType, 3, "VEC3", 0, true);
  const uint16_t uv[] = {0, 0, 1, 0, 0, 2};
  const int t = b.addAccessor(b.addBufferView(uv, sizeof uv), test::kUnsignedShort, 3, "VEC2");
  const int mesh = b.addMesh({{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", t}});
  b.addNode({{"mesh", mesh}, {"scale", {0.001, 0.001, 0.001}}});
  test::rootsAll(b);
  if (declare) b.useExtension("KHR_mesh_quantization", true);
  return b;
}

std::string loadError(const GltfBuilder& b, const std::string& name) {
  try {
    test::load(b, name);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

TEST(MeshQuantization, IntegerAttributesReadAsTheFloatsTheyEncode) {
  const Scene s = test::load(quantizedTriangle(true), "quantized");
  ASSERT_EQ(s.positions.size(), 3u);
  test::expectVecNear(s.positions[0], {0, 0, 0});
  test::expectVecNear(s.positions[1], {1, 0, 0});
  test::expectVecNear(s.positions[2], {0, 2, 0});
  for (vec3 nrm : s.normals) test::expectVecNear(nrm, {0, 0, 1});
  ASSERT_EQ(s.uv0.size(), 3u);
  EXPECT_EQ(s.uv0[1], vec2(1, 0));
  EXPECT_EQ(s.uv0[2], vec2(0, 2));
  EXPECT_TRUE(s.effects.ignoredExtensions.empty());
}

TEST(MeshQuantization, SignedNormalizedByteNormalsReadAsUnitNormals) {
  GltfBuilder b = quantizedTriangle(true, kByte);
  const Scene s = test::load(b, "quantized-bytes");
  for (vec3 nrm : s.normals) test::expectVecNear(nrm, {0, 0, 1});
}

TEST(MeshQuantization, UndeclaredIntegerPositionsAreRefused) {
  const std::string e = loadError(quantizedTriangle(false), "undeclared");
  EXPECT_NE(e.find("POSITION"), std::string::npos) << e;
  EXPECT_NE(e.find("without declaring KHR_mesh_quantization"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(MeshQuantization, TypesTheExtensionDoesNotAllowAreRefused) {
  // Unsigned normals cannot point both ways: KHR_mesh_quantization allows only signed ones.
  const std::string e = loadError(quantizedTriangle(true, test::kUnsignedByte), "unsigned-normals");
  EXPECT_NE(e.find("NORMAL"), std::string::npos) << e;
  EXPECT_NE(e.find("neither glTF nor KHR_mesh_quantization allows"), std::string::npos) << e;
}

}  // namespace
}  // namespace quartet
