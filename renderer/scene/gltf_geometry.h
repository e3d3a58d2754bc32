#pragma once
// glTF mesh primitives → the Scene's world-space triangle soup.
#include <cstddef>
#include <map>

#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"

namespace quartet::gltf {

struct GeometryStats {
  std::map<int, size_t> degenerateByMesh;       // zero-area triangles dropped, per glTF mesh
  std::map<int, size_t> repairedNormalsByMesh;  // zero, NaN or infinite NORMALs replaced
};

// Appends every primitive of mesh `meshIndex` placed by `world` (a node's world matrix).
// Triangle strips and fans become triangle lists; points and lines are an error.
void appendMeshInstance(Context& ctx, int meshIndex, const glm::dmat4& world, GeometryStats& stats);

// One warning line per mesh that lost degenerate triangles, and one line counting the vertex
// normals that were repaired.
void reportDegenerates(Context& ctx, const GeometryStats& stats);

}  // namespace quartet::gltf
