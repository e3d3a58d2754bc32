// EXT_mesh_gpu_instancing: a node's per-instance TRANSLATION / ROTATION / SCALE place its mesh
// once per instance, exactly as that many nodes with the same TRS would (mirroring and
// non-uniform scale included); emitters count once per instance; corrupt attributes are refused
// in one line.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gltf_builder.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

using test::GltfBuilder;

// The triangle's front-face normal from its winding.
vec3 geometricNormal(const Scene& s, size_t t) {
  const uvec3 tri = s.triangles[t];
  const vec3 p0 = s.positions[tri.x], p1 = s.positions[tri.y], p2 = s.positions[tri.z];
  return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

struct Trs {
  vec3 t;
  glm::quat r;  // (w, x, y, z)
  vec3 s;
};

const std::vector<Trs>& instances() {
  const float h = std::sqrt(0.5f);
  static const std::vector<Trs> v = {
      {{0, 0, 0}, {1, 0, 0, 0}, {1, 1, 1}},
      {{10, 0, 0}, {h, h, 0, 0}, {2, 3, 4}},    // 90° about +x, non-uniform scale
      {{0, 10, -2}, {h, 0, h, 0}, {1, 1, -1}},  // 90° about +y, mirrored in z
  };
  return v;
}

// The quad under one node with EXT_mesh_gpu_instancing, or under one node per instance.
GltfBuilder instancedQuads(bool gpuInstancing, int material = -1) {
  GltfBuilder b = material >= 0 ? GltfBuilder() : test::litBuilder();
  if (material >= 0) material = b.addMaterial({{"emissiveFactor", {1, 1, 1}}});
  const int mesh = b.addQuadMesh(material);
  if (gpuInstancing) {
    std::vector<vec3> t, s;
    std::vector<float> r;
    for (const Trs& i : instances()) {
      t.push_back(i.t);
      s.push_back(i.s);
      r.push_back(i.r.x), r.push_back(i.r.y), r.push_back(i.r.z), r.push_back(i.r.w);
    }
    const int ta = b.addVec3(t), sa = b.addVec3(s);
    const int ra = b.addAccessor(b.addBufferView(r.data(), r.size() * sizeof(float)), test::kFloat,
                                 instances().size(), "VEC4");
    b.addNode({{"mesh", mesh},
               {"translation", {0, 0, 1}},
               {"extensions",
                {{"EXT_mesh_gpu_instancing",
                  {{"attributes", {{"TRANSLATION", ta}, {"ROTATION", ra}, {"SCALE", sa}}}}}}}});
    b.useExtension("EXT_mesh_gpu_instancing", true);
  } else {
    // The node's own translation, then each instance's T·R·S.
    std::vector<int> children;
    const int parent = b.addNode({{"translation", {0, 0, 1}}});
    for (const Trs& i : instances()) {
      nlohmann::json node = {{"mesh", mesh}};
      node["translation"] = {i.t.x, i.t.y, i.t.z};
      node["rotation"] = {i.r.x, i.r.y, i.r.z, i.r.w};
      node["scale"] = {i.s.x, i.s.y, i.s.z};
      children.push_back(b.addNode(node));
    }
    b.doc["nodes"][parent]["children"] = children;
    std::vector<int> roots;
    for (size_t n = 0; n < b.doc["nodes"].size(); ++n)
      if (std::find(children.begin(), children.end(), int(n)) == children.end())
        roots.push_back(int(n));
    b.setScene(roots);
    return b;
  }
  test::rootsAll(b);
  return b;
}

// Flattened, both files give the same world-space triangles; instancing_test.cpp checks the
// instanced layout against this one.
TEST(GpuInstancing, InstancesPlaceTheMeshAsNodesWouldMirroredAndScaledIncluded) {
  const Scene gpu = test::load(instancedQuads(true), "gpu-instances", GeometryLayout::Flattened);
  const Scene nodes =
      test::load(instancedQuads(false), "node-instances", GeometryLayout::Flattened);
  ASSERT_EQ(gpu.triangles.size(), 2 * instances().size());
  ASSERT_EQ(gpu.positions.size(), nodes.positions.size());
  for (size_t i = 0; i < gpu.positions.size(); ++i) {
    test::expectVecNear(gpu.positions[i], nodes.positions[i], 1e-5f);
    test::expectVecNear(gpu.normals[i], nodes.normals[i], 1e-5f);
  }
  for (size_t t = 0; t < gpu.triangles.size(); ++t) {
    EXPECT_EQ(gpu.triangles[t], nodes.triangles[t]) << "winding of triangle " << t;
    test::expectVecNear(geometricNormal(gpu, t), geometricNormal(nodes, t), 1e-5f);
  }
  // The second instance: local (1, 1, 0) → scale (2, 3, 0) → 90° about x (2, 0, 3) → + (10,0,0)
  // → + the node's (0, 0, 1).
  bool found = false;
  for (vec3 p : gpu.positions) found |= glm::length(p - vec3(12, 0, 4)) < 1e-5f;
  EXPECT_TRUE(found);
  EXPECT_TRUE(gpu.effects.ignoredExtensions.empty());
}

TEST(GpuInstancing, AnInstancedEmitterIsOneLightPerInstanceWithItsFlattenedPower) {
  const Scene gpu = test::load(instancedQuads(true, 0), "gpu-lamps");
  const Scene nodes = test::load(instancedQuads(false, 0), "node-lamps");
  const Scene flat = test::load(instancedQuads(true, 0), "flat-lamps", GeometryLayout::Flattened);
  ASSERT_EQ(gpu.meshes.size(), 1u);
  EXPECT_EQ(gpu.triangles.size(), 2u);  // the quad, stored once
  ASSERT_EQ(gpu.lights.size(), instances().size());
  ASSERT_EQ(nodes.lights.size(), instances().size());
  ASSERT_EQ(flat.lights.size(), 2 * instances().size());  // one per emissive triangle
  auto totalPower = [](const Scene& s) {
    double p = 0.0;
    for (const Light& l : s.lights) p += l.power;
    return p;
  };
  // Areas 1, 6 (2·3, rotation keeps it) and 1 (mirroring keeps it): 8 in all, Φ = π·A·L.
  EXPECT_NEAR(totalPower(flat), kPi * 8.0, 1e-3);
  EXPECT_NEAR(totalPower(gpu), totalPower(flat), 1e-5 * totalPower(flat));
  EXPECT_NEAR(totalPower(nodes), totalPower(flat), 1e-5 * totalPower(flat));
  for (size_t i = 0; i < gpu.lights.size(); ++i) {
    EXPECT_EQ(gpu.lights[i].instance, i);
    EXPECT_NEAR(gpu.lights[i].area, nodes.lights[i].area, 1e-5f);
  }
}

std::string loadError(GltfBuilder b, const std::string& name) {
  try {
    test::load(b, name);
  } catch (const SceneError& e) {
    return e.what();
  }
  return {};
}

nlohmann::json& attributes(GltfBuilder& b) {
  for (auto& node : b.doc["nodes"])
    if (node.contains("extensions") && node["extensions"].contains("EXT_mesh_gpu_instancing"))
      return node["extensions"]["EXT_mesh_gpu_instancing"]["attributes"];
  throw std::logic_error("no instanced node");
}

TEST(GpuInstancing, CorruptAttributesAreRefusedInOneLine) {
  auto expectError = [](GltfBuilder b, const std::string& name, const std::string& needle) {
    const std::string e = loadError(b, name);
    EXPECT_NE(e.find(needle), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find("EXT_mesh_gpu_instancing"), std::string::npos) << name << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  };
  {
    GltfBuilder b = instancedQuads(true);
    attributes(b)["SCALE"] = b.addVec3({{1, 1, 1}, {1, 1, 1}});  // 2 values for 3 instances
    expectError(b, "counts", "one value per instance");
  }
  {
    GltfBuilder b = instancedQuads(true);
    const float zero[4] = {0, 0, 0, 0};
    const float one[4] = {0, 0, 0, 1};
    std::vector<float> r;
    for (int i = 0; i < 3; ++i) r.insert(r.end(), i == 1 ? zero : one, (i == 1 ? zero : one) + 4);
    attributes(b)["ROTATION"] =
        b.addAccessor(b.addBufferView(r.data(), r.size() * 4), test::kFloat, 3, "VEC4");
    expectError(b, "zero-quaternion", "zero quaternion at element 1");
  }
  {
    GltfBuilder b = instancedQuads(true);
    attributes(b)["TRANSLATION"] = 99;
    expectError(b, "missing-accessor", "accessor 99");
  }
  {
    GltfBuilder b = instancedQuads(true);
    attributes(b)["TRANSLATION"] = b.addVec2({{0, 0}, {1, 1}, {2, 2}});
    expectError(b, "vec2-translation", "must be VEC3");
  }
  {
    GltfBuilder b = instancedQuads(true);
    attributes(b) = {{"_ID", 0}};  // a custom attribute alone places nothing
    expectError(b, "no-attributes", "none of TRANSLATION, ROTATION, SCALE");
  }
  {
    GltfBuilder b = instancedQuads(true);
    attributes(b)["SCALE"] = b.addVec3({{1, 1, 1}, {1e30f, 1e30f, 1e30f}, {1, 1, 1}});
    b.doc["nodes"].back()["scale"] = {1e30, 1e30, 1e30};
    expectError(b, "overflow", "non-finite");
  }
}

}  // namespace
}  // namespace quartet
