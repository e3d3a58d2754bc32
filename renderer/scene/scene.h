#pragma once
// A scene as one triangle soup (per-vertex attributes, per-triangle material and emitter):
// meshes drawn once baked into world space, meshes drawn more often stored once in their own
// space and placed by instances (scene/instances.h); materials, textures, emitters with their
// power distribution, cameras. Flat arrays keep the per-hit path to a few indexed loads.
#include <memory>
#include <string>
#include <vector>

#include "material/material.h"
#include "material/texture.h"
#include "math/vec.h"
#include "sampling/distribution1d.h"
#include "scene/camera.h"
#include "scene/effects.h"
#include "scene/environment.h"
#include "scene/instances.h"
#include "scene/light.h"

namespace quartet {

// One phase of reading a scene and its wall time, for the load-time readouts (quartet-render, the
// session log, the bench).
struct LoadPhaseTime {
  std::string name;
  double seconds = 0.0;
};

// "read 0.01 s, parse 0.40 s, …": the phases in order.
std::string describeLoadPhases(const std::vector<LoadPhaseTime>& phases);

// Scene::materials' size limit: a measurement point stores its material in 16 bits.
inline constexpr size_t kMaxMaterials = 65536;

struct Scene {
  std::string path;  // the file it came from, for messages

  // Geometry. Triangles and vertices below the first mesh's (worldTriangleCount(),
  // worldVertexCount()) are in world space,
  // wound so that the geometric normal cross(p1−p0, p2−p0) is the glTF front face (the loader
  // flips winding under negative-determinant transforms); the rest belong to `meshes`, in glTF's
  // own winding and space (scene/placed_triangle.h places them).
  std::vector<vec3> positions;
  std::vector<vec3> normals;  // unit; generated when the file has none
  std::vector<vec2> uv0;      // TEXCOORD_0, (0,0) when absent
  std::vector<vec2> uv1;      // TEXCOORD_1, copies uv0 when absent
  std::vector<vec3> colors;   // COLOR_0 (RGB, linear); empty when no primitive has one
  std::vector<uvec3> triangles;
  std::vector<uint32_t> triMaterial;
  // Emissive triangles: world triangles' index into lights, a prototype triangle's slot in its
  // MeshPrototype::emitters; −1 otherwise (lightOfTriangle in placed_triangle.h reads both).
  std::vector<int32_t> triLight;
  std::vector<MeshPrototype> meshes;  // in triangle and vertex order, after the baked geometry
  std::vector<Instance> instances;

  std::vector<Material> materials;
  std::vector<Texture> textures;

  std::vector<Light> lights;
  Distribution1D lightPower;  // pmf over lights ∝ Light::power
  // The environment (scene/environment.h), when one was given: lights[environmentLight] is its
  // entry in the choice of emitter. Shared: a copy of the scene (the bench's stripped copies)
  // does not copy the map.
  std::shared_ptr<const EnvironmentMap> environment;
  int32_t environmentLight = -1;

  std::vector<Camera> cameras;  // in glTF node order; may be empty
  Bounds3 bounds;
  Effects effects;
  std::vector<std::string> warnings;      // non-fatal findings of the loader, one line each
  std::vector<LoadPhaseTime> loadPhases;  // the loader's, in order (EmbreeBvh adds its build)

  uint32_t worldTriangleCount() const {
    return static_cast<uint32_t>(meshes.empty() ? triangles.size() : meshes.front().firstTriangle);
  }
  uint32_t worldVertexCount() const {
    return static_cast<uint32_t>(meshes.empty() ? positions.size() : meshes.front().firstVertex);
  }
  // Triangles as drawn: the baked ones plus each instance's prototype.
  uint64_t drawnTriangleCount() const {
    uint64_t n = worldTriangleCount();
    for (const Instance& in : instances) n += meshes[in.mesh].triangleCount;
    return n;
  }
};

}  // namespace quartet
