#pragma once
// Geometry drawn more than once (glTF meshes under several nodes, EXT_mesh_gpu_instancing) kept
// once in object space and placed by instances, as Cycles, pbrt-v4 and Embree's tutorials do:
// memory and build time grow with what the file holds, not with what it draws. A mesh drawn
// once is baked into world space instead (the cheaper one-level traversal).
#include <cstdint>
#include <vector>

#include "material/surface_hit.h"
#include "math/vec.h"
#include "sampling/distribution1d.h"

namespace quartet {

// A glTF mesh stored once: a contiguous range of Scene::triangles whose vertex indices point into
// [firstVertex, firstVertex + vertexCount) of the vertex arrays, all in the mesh's own space.
struct MeshPrototype {
  uint32_t firstTriangle = 0, triangleCount = 0;
  uint32_t firstVertex = 0, vertexCount = 0;
  Bounds3 bounds;  // object space
  // Its emissive triangles (Scene::triangles indices) and a pmf over them ∝ object-space area ×
  // luminance of the emission; Scene::triLight of each is its slot here.
  std::vector<uint32_t> emitters;
  Distribution1D emitterPower;
};

// One placement of a prototype: p_world = linear · p + translation.
struct Instance {
  mat3 linear{1.f};
  vec3 translation{0.f};
  // Normals map by the cofactor matrix of `linear` times sign(det): the inverse transpose's
  // direction, defined for any matrix, facing the transformed front side.
  mat3 normal{1.f};
  // |linear| element-wise: bounds the rounding of a transformed point (ray offsets).
  mat3 absLinear{1.f};
  uint32_t mesh = 0;
  int32_t light = -1;  // Scene::lights entry of this instance's emission, −1 when it has none
  // det(linear) < 0: the prototype's winding faces the back, so the front-face normal is
  // −cross(p1 − p0, p2 − p0).
  bool mirrored = false;
};

// The instance placing `world` (column-major affine, a node's world matrix), its normal map and
// orientation derived.
Instance makeInstance(const mat4& world, uint32_t mesh);

}  // namespace quartet
