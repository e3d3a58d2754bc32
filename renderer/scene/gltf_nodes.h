#pragma once
// The glTF node hierarchy: validation (indices, single parent, no cycles), the root set of the
// scene to render, and a depth-first walk that hands each node its world matrix.
#include <functional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"

namespace quartet::gltf {

// Every child index valid, no node with two parents, no cycle (glTF 2.0 §3.5.3: the hierarchy
// is a set of disjoint strict trees). Throws SceneError otherwise.
void validateNodeGraph(const Context& ctx);

// scenes[scene], else scenes[0], else every node without a parent.
std::vector<int> sceneRoots(const Context& ctx);

// Calls visit(node, world) for every node below `roots`, parents before children, children in
// file order. World matrices are composed in double and must be finite as floats.
void walkNodes(const Context& ctx, const std::vector<int>& roots,
               const std::function<void(int, const glm::dmat4&)>& visit);

}  // namespace quartet::gltf
