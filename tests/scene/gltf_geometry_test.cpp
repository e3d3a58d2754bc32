// Geometry of loaded glTF scenes: transforms, winding, indices, normals, UVs, containers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gltf_builder.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

using test::GltfBuilder;
using json = nlohmann::json;

using test::expectVecNear;
using test::litBuilder;
using test::load;
using test::rootsAll;

vec3 geometricNormal(const Scene& s, size_t t) {
  uvec3 tri = s.triangles[t];
  vec3 p0 = s.positions[tri.x], p1 = s.positions[tri.y], p2 = s.positions[tri.z];
  return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

TEST(GltfGeometry, TrsTransformMovesPositionsAndRotatesNormals) {
  GltfBuilder b = litBuilder();
  int mesh = b.addQuadMesh();
  // Rotation of 90° about +x: (x, y, z) → (x, −z, y); then scale (2, 3, 4) applied first.
  const float h = std::sqrt(0.5f);
  b.addNode({{"mesh", mesh},
             {"translation", {1, 2, 3}},
             {"rotation", {h, 0, 0, h}},
             {"scale", {2, 3, 4}}});
  rootsAll(b);
  Scene s = load(b, "trs");
  ASSERT_EQ(s.positions.size(), 4u);
  // p = T + R·S·p_local; local (1,1,0) → S (2,3,0) → R (2,0,3) → +T (3,2,6).
  expectVecNear(s.positions[0], {1, 2, 3});
  expectVecNear(s.positions[1], {3, 2, 3});
  expectVecNear(s.positions[2], {3, 2, 6});
  // Normal (0,0,1) under inverse transpose of R·S: R·(0,0,1/4) normalised = (0,−1,0).
  for (vec3 n : s.normals) expectVecNear(n, {0, -1, 0});
  expectVecNear(geometricNormal(s, 0), {0, -1, 0});
}

TEST(GltfGeometry, MatrixTransformAndNonUniformScaleNormals) {
  GltfBuilder b = litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const float inv = 1.f / std::sqrt(2.f);
  int nrm = b.addVec3({{inv, inv, 0}, {inv, inv, 0}, {inv, inv, 0}});
  int mesh = b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}});
  // Column-major: scale x by 2, translate by (5, 0, −1).
  b.addNode({{"mesh", mesh}, {"matrix", {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, -1, 1}}});
  rootsAll(b);
  Scene s = load(b, "matrix");
  ASSERT_EQ(s.positions.size(), 3u);
  expectVecNear(s.positions[1], {7, 0, -1});
  expectVecNear(s.positions[2], {5, 1, -1});
  // Inverse transpose diag(1/2, 1, 1): (1,1,0)/√2 → (0.5, 1, 0) normalised.
  vec3 expected = glm::normalize(vec3(0.5f, 1.f, 0.f));
  for (vec3 n : s.normals) expectVecNear(n, expected);
}

TEST(GltfGeometry, NegativeScaleKeepsFrontFace) {
  GltfBuilder b = litBuilder();
  int mesh = b.addQuadMesh();
  b.addNode({{"mesh", mesh}, {"scale", {-1, 1, 1}}});  // mirror in x: det < 0
  rootsAll(b);
  Scene s = load(b, "mirror");
  ASSERT_EQ(s.triangles.size(), 2u);
  // The front face (+z normal) is still +z after mirroring x; winding must say so too.
  for (size_t t = 0; t < s.triangles.size(); ++t) expectVecNear(geometricNormal(s, t), {0, 0, 1});
  for (vec3 n : s.normals) expectVecNear(n, {0, 0, 1});
  expectVecNear(s.positions[1], {-1, 0, 0});
}

TEST(GltfGeometry, MirrorWithoutNormalsGeneratesFrontFacingNormals) {
  GltfBuilder b = litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int mesh = b.addMesh({{"POSITION", pos}});
  b.addNode({{"mesh", mesh}, {"scale", {1, 1, -1}}});
  rootsAll(b);
  Scene s = load(b, "mirror-gen");
  // Mirroring z flips the front face to −z.
  expectVecNear(geometricNormal(s, 0), {0, 0, -1});
  for (vec3 n : s.normals) expectVecNear(n, {0, 0, -1});
}

TEST(GltfGeometry, NestedHierarchyComposesParentFirst) {
  GltfBuilder b = litBuilder();
  int mesh = b.addQuadMesh();
  int leaf = b.addNode({{"mesh", mesh}, {"translation", {1, 0, 0}}});
  int middle = b.addNode({{"children", {leaf}}, {"scale", {2, 2, 2}}});
  int root = b.addNode({{"children", {middle}}, {"translation", {0, 0, 10}}});
  b.setScene({0, root});
  Scene s = load(b, "nested");
  ASSERT_EQ(s.positions.size(), 4u);
  // root·middle·leaf·p: (0,0,0) → leaf (1,0,0) → ×2 (2,0,0) → +z10.
  expectVecNear(s.positions[0], {2, 0, 10});
  expectVecNear(s.positions[2], {4, 2, 10});
  expectVecNear(s.bounds.lo, {2, 0, 10});
  expectVecNear(s.bounds.hi, {4, 2, 10});
}

TEST(GltfGeometry, IndexComponentTypesAndNonIndexed) {
  const std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int kind = 0; kind < 4; ++kind) {
    GltfBuilder b = litBuilder();
    int pos = b.addPositions(quad);
    int idx = kind == 0   ? b.addIndicesU8({0, 1, 2, 0, 2, 3})
              : kind == 1 ? b.addIndicesU16({0, 1, 2, 0, 2, 3})
              : kind == 2 ? b.addIndicesU32({0, 1, 2, 0, 2, 3})
                          : -1;
    if (kind == 3) pos = b.addPositions({quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]});
    b.addNode({{"mesh", b.addMesh({{"POSITION", pos}}, idx)}});
    rootsAll(b);
    Scene s = load(b, "indices" + std::to_string(kind));
    ASSERT_EQ(s.triangles.size(), 2u) << kind;
    uvec3 t1 = s.triangles[1];
    expectVecNear(s.positions[t1.x], {0, 0, 0});
    expectVecNear(s.positions[t1.y], {1, 1, 0});
    expectVecNear(s.positions[t1.z], {0, 1, 0});
    for (size_t t = 0; t < 2; ++t) expectVecNear(geometricNormal(s, t), {0, 0, 1});
  }
}

TEST(GltfGeometry, StripsAndFansBecomeTriangles) {
  const std::vector<vec3> quad = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  GltfBuilder strip = litBuilder();
  strip.addNode({{"mesh", strip.addMesh({{"POSITION", strip.addPositions(quad)}}, -1, -1, 5)}});
  rootsAll(strip);
  Scene s = load(strip, "strip");
  ASSERT_EQ(s.triangles.size(), 2u);
  for (size_t t = 0; t < 2; ++t) expectVecNear(geometricNormal(s, t), {0, 0, 1});

  GltfBuilder fan = litBuilder();
  const std::vector<vec3> disc = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  fan.addNode({{"mesh", fan.addMesh({{"POSITION", fan.addPositions(disc)}}, -1, -1, 6)}});
  rootsAll(fan);
  Scene f = load(fan, "fan");
  ASSERT_EQ(f.triangles.size(), 3u);
  for (size_t t = 0; t < 3; ++t) expectVecNear(geometricNormal(f, t), {0, 0, 1});
}

TEST(GltfGeometry, GeneratedNormalsAreAreaWeighted) {
  GltfBuilder b = litBuilder();
  // Two triangles sharing the edge (0,0,0)–(1,0,0): one in z = 0 (normal +z, area 2), one in
  // y = 0 (normal −y, area 0.5). The shared vertices get the area-weighted sum, normalised.
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 4, 0}, {0, 0, -1}});
  int idx = b.addIndicesU8({0, 1, 2, 0, 3, 1});
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}}, idx)}});
  rootsAll(b);
  Scene s = load(b, "gen-normals");
  // Face A = cross((1,0,0),(0,4,0)) = (0,0,4); face B = cross((0,0,−1),(1,0,0)) = (0,−1,0).
  expectVecNear(s.normals[0], glm::normalize(vec3(0, -1, 4)));
  expectVecNear(s.normals[1], glm::normalize(vec3(0, -1, 4)));
  expectVecNear(s.normals[2], {0, 0, 1});
  expectVecNear(s.normals[3], {0, -1, 0});
}

TEST(GltfGeometry, ZeroNormalsAreReplacedByFaceNormals) {
  GltfBuilder b = litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  int nrm = b.addVec3({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}})}});
  rootsAll(b);
  Scene s = load(b, "zero-normals");
  expectVecNear(s.normals[0], {1, 0, 0});
  expectVecNear(s.normals[1], {1, 0, 0});
  expectVecNear(s.normals[2], {1, 0, 0});
  EXPECT_TRUE(test::hasWarningContaining(s, "repaired 2 zero, NaN or infinite vertex normals"));
}

TEST(GltfGeometry, DegenerateTrianglesAreDroppedWithWarning) {
  GltfBuilder b = litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}});
  int idx = b.addIndicesU8({0, 1, 2, 0, 1, 3, 2, 2, 2});  // 2nd collinear, 3rd repeated
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}}, idx)}});
  rootsAll(b);
  Scene s = load(b, "degenerate");
  EXPECT_EQ(s.triangles.size(), 1u);
  EXPECT_TRUE(test::hasWarningContaining(s, "dropped 2 degenerate"));
}

TEST(GltfGeometry, TexcoordsFloatAndNormalizedIntegers) {
  GltfBuilder b = litBuilder();
  int pos = b.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int uv0 = b.addVec2({{0.25f, 0.5f}, {1.5f, -2.f}, {0, 1}});
  const uint16_t u16[] = {0, 65535, 32768, 0, 65535, 65535};
  int uv1 =
      b.addAccessor(b.addBufferView(u16, sizeof(u16)), test::kUnsignedShort, 3, "VEC2", 0, true);
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}, {"TEXCOORD_0", uv0}, {"TEXCOORD_1", uv1}})}});
  rootsAll(b);
  Scene s = load(b, "uvs");
  ASSERT_EQ(s.uv0.size(), 3u);
  EXPECT_FLOAT_EQ(s.uv0[0].x, 0.25f);
  EXPECT_FLOAT_EQ(s.uv0[1].y, -2.f);
  EXPECT_FLOAT_EQ(s.uv1[0].y, 1.f);
  EXPECT_NEAR(s.uv1[1].x, 32768.f / 65535.f, 1e-7f);
  EXPECT_FLOAT_EQ(s.uv1[2].x, 1.f);

  GltfBuilder c = litBuilder();
  const uint8_t u8[] = {255, 0, 51, 102, 0, 255};
  int pos2 = c.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  int uv = c.addAccessor(c.addBufferView(u8, sizeof(u8)), test::kUnsignedByte, 3, "VEC2", 0, true);
  c.addNode({{"mesh", c.addMesh({{"POSITION", pos2}, {"TEXCOORD_0", uv}})}});
  rootsAll(c);
  Scene t = load(c, "uv-u8");
  EXPECT_FLOAT_EQ(t.uv0[0].x, 1.f);
  EXPECT_FLOAT_EQ(t.uv0[1].x, 0.2f);
  EXPECT_FLOAT_EQ(t.uv0[1].y, 0.4f);
  // TEXCOORD_1 absent: copies TEXCOORD_0.
  EXPECT_FLOAT_EQ(t.uv1[1].y, 0.4f);
}

TEST(GltfGeometry, MissingTexcoordsAreZero) {
  GltfBuilder b = litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  rootsAll(b);
  Scene s = load(b, "no-uv");
  ASSERT_EQ(s.uv0.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(s.uv0[i], vec2(0.f));
    EXPECT_EQ(s.uv1[i], vec2(0.f));
  }
}

TEST(GltfGeometry, InterleavedAttributesHonourByteStride) {
  GltfBuilder b = litBuilder();
  // Vertex = position (12 bytes) + normal (12 bytes) + 8 bytes padding: stride 32.
  struct Vertex {
    float p[3], n[3], pad[2];
  };
  const Vertex v[3] = {{{0, 0, 0}, {0, 0, 1}, {9, 9}},
                       {{1, 0, 0}, {0, 0, 1}, {9, 9}},
                       {{0, 1, 0}, {0, 0, 1}, {9, 9}}};
  int view = b.addBufferView(v, sizeof(v), sizeof(Vertex));
  int pos = b.addAccessor(view, test::kFloat, 3, "VEC3", 0);
  int nrm = b.addAccessor(view, test::kFloat, 3, "VEC3", 12);
  b.addNode({{"mesh", b.addMesh({{"POSITION", pos}, {"NORMAL", nrm}})}});
  rootsAll(b);
  Scene s = load(b, "stride");
  ASSERT_EQ(s.positions.size(), 3u);
  expectVecNear(s.positions[1], {1, 0, 0});
  expectVecNear(s.positions[2], {0, 1, 0});
  for (vec3 n : s.normals) expectVecNear(n, {0, 0, 1});
}

TEST(GltfGeometry, SceneSelection) {
  GltfBuilder b = litBuilder();
  int quad = b.addQuadMesh();
  int near = b.addNode({{"mesh", quad}});
  int far = b.addNode({{"mesh", quad}, {"translation", {0, 0, -7}}});
  b.doc["scenes"] = json::array({{{"nodes", {0, near}}}, {{"nodes", {0, far}}}});
  b.doc["scene"] = 1;
  Scene chosen = load(b, "scene-default");
  expectVecNear(chosen.positions[0], {0, 0, -7});

  b.doc.erase("scene");  // no default → scenes[0]
  Scene first = load(b, "scene-zero");
  expectVecNear(first.positions[0], {0, 0, 0});

  b.doc.erase("scenes");  // no scenes → every root node
  Scene all = load(b, "scene-none");
  EXPECT_EQ(all.drawnTriangleCount(), 4u);
}

TEST(GltfGeometry, MeshInstancedByTwoNodes) {
  GltfBuilder b = litBuilder();
  int quad = b.addQuadMesh();
  b.addNode({{"mesh", quad}});
  b.addNode({{"mesh", quad}, {"translation", {3, 0, 0}}});
  rootsAll(b);
  // Flattened, each node's copy is its own world-space geometry; instanced, the quad is stored
  // once and drawn twice (instancing_test.cpp compares the two).
  Scene flat = load(b, "instances-flat", GeometryLayout::Flattened);
  EXPECT_EQ(flat.triangles.size(), 4u);
  EXPECT_EQ(flat.positions.size(), 8u);
  expectVecNear(flat.bounds.hi, {4, 1, 0});
  Scene s = load(b, "instances");
  EXPECT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.positions.size(), 4u);
  ASSERT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.drawnTriangleCount(), 4u);
  expectVecNear(s.bounds.hi, {4, 1, 0});
}

TEST(GltfGeometry, GlbContainer) {
  GltfBuilder b = litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}, {"translation", {0, 2, 0}}});
  rootsAll(b);
  std::string dir = test::scratchDir("glb");
  Scene s = loadGltfScene(b.writeGlb(dir + "/scene.glb"));
  ASSERT_EQ(s.triangles.size(), 2u);
  expectVecNear(s.positions[2], {1, 3, 0});
  // GLB bytes under a .gltf name are recognised by their magic.
  std::filesystem::copy_file(dir + "/scene.glb", dir + "/renamed.gltf");
  EXPECT_EQ(loadGltfScene(dir + "/renamed.gltf").triangles.size(), 2u);
}

TEST(GltfGeometry, ExternalBinBuffer) {
  GltfBuilder b = litBuilder();
  b.addNode({{"mesh", b.addQuadMesh()}});
  rootsAll(b);
  std::string dir = test::scratchDir("external");
  Scene s = loadGltfScene(b.writeGltfWithBin(dir + "/scene.gltf", "scene data.bin"));
  EXPECT_EQ(s.triangles.size(), 2u);
  std::filesystem::remove(dir + "/scene data.bin");
  EXPECT_THROW(loadGltfScene(dir + "/scene.gltf"), SceneError);
}

TEST(GltfGeometry, ShippedSceneWithExternalBin) {
  // tests/data/good/quad_external.gltf + quad_external.bin: an emissive quad over a floor.
  Scene s = loadGltfScene(QUARTET_TEST_DATA_DIR "/good/quad_external.gltf");
  EXPECT_EQ(s.triangles.size(), 4u);
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.cameras.size(), 1u);
}

TEST(GltfGeometry, TriangleArraysAreConsistent) {
  GltfBuilder b = litBuilder();
  int emissive = b.addMaterial({{"emissiveFactor", {1, 1, 1}}});
  b.addNode({{"mesh", b.addQuadMesh(emissive)}});
  b.addNode({{"mesh", b.addQuadMesh()}, {"translation", {0, 0, -1}}});
  rootsAll(b);
  Scene s = load(b, "arrays");
  EXPECT_EQ(s.triangles.size(), s.triMaterial.size());
  EXPECT_EQ(s.triangles.size(), s.triLight.size());
  EXPECT_EQ(s.positions.size(), s.normals.size());
  EXPECT_EQ(s.positions.size(), s.uv0.size());
  EXPECT_EQ(s.positions.size(), s.uv1.size());
  for (uvec3 t : s.triangles) EXPECT_LT(glm::max(t.x, glm::max(t.y, t.z)), s.positions.size());
  for (uint32_t m : s.triMaterial) EXPECT_LT(m, s.materials.size());
}

}  // namespace
}  // namespace quartet
