#pragma once
// glTF perspective cameras → Camera, placed by the world matrix of the node that holds them.
#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"

namespace quartet::gltf {

// Appends the camera of `node` to Scene::cameras (orthographic ones are skipped with a warning).
void addNodeCamera(Context& ctx, int node, const glm::dmat4& world);

}  // namespace quartet::gltf
