#pragma once
// EXT_mesh_gpu_instancing: a node drawing its mesh many times, each instance placed by per-
// instance TRANSLATION, ROTATION and SCALE accessors (glTF-Transform, three.js, Babylon and
// gltfpack write it). Each instance is a draw of the mesh like a node's (gltf_placement.h): kept
// as an Instance, or flattened when the layout asks.
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"

namespace quartet::gltf {

inline constexpr const char* kGpuInstancing = "EXT_mesh_gpu_instancing";

// The node's instance matrices T·R·S (local to the node), or empty when the node has no
// EXT_mesh_gpu_instancing. Fails in one line naming the node and accessor when an attribute is
// missing its accessor, of the wrong type, non-finite, a zero quaternion, or when the attributes'
// counts differ.
std::vector<glm::dmat4> gpuInstanceMatrices(const Context& ctx, int nodeIndex);

// Triangles mesh `meshIndex` appends per draw (indices / 3, or vertices / 3 unindexed), for
// refusing geometry too large to hold before any of it is allocated.
size_t meshTriangleCount(const Context& ctx, int meshIndex);
// Its vertices (POSITION counts), for the same estimate.
size_t meshVertexCount(const Context& ctx, int meshIndex);

}  // namespace quartet::gltf
