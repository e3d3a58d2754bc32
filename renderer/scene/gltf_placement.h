#pragma once
// Where each drawn mesh goes: a glTF mesh drawn once (by one node, or one EXT_mesh_gpu_instancing
// instance) is baked into world space; a mesh drawn more often becomes one MeshPrototype in its
// own space and one Instance per draw (scene/instances.h), unless the layout asks for every draw
// flattened (the reference the instanced layout is tested against).
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"
#include "scene/gltf_geometry.h"
#include "scene/gltf_loader.h"

namespace quartet::gltf {

struct MeshDraw {
  int node;
  int mesh;
  glm::dmat4 world;
};

// The draws of node `index` (mesh n.mesh, world matrix `world`): one, or one per
// EXT_mesh_gpu_instancing instance, appended to *draws.
void collectDraws(const Context& ctx, int index, const glm::dmat4& world,
                  std::vector<MeshDraw>* draws);

// Fills the scene's geometry, prototypes and instances from the draws, in their order (baked
// geometry first, then prototypes), and Scene::bounds. Refuses a flattening that 32-bit
// triangle indices cannot hold before allocating it.
// progress (may be null) advances through the geometry phase and can cancel.
void placeDraws(Context& ctx, const std::vector<MeshDraw>& draws, GeometryLayout layout,
                GeometryStats& stats, const LoadProgress* progress);

}  // namespace quartet::gltf
