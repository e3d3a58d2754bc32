#include "scene/gltf_nodes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cfloat>
#include <utility>

namespace quartet::gltf {
namespace {

std::string nodeName(const Context& ctx, int index) {
  return describeObject("node", index, ctx.model.nodes[index].name);
}

// Finite and representable as float: the renderer stores transformed data in float.
bool finiteAsFloat(double v) {
  return std::isfinite(v) && std::abs(v) <= FLT_MAX;
}

void requireFinite(const Context& ctx, int index, const std::vector<double>& values,
                   const char* property) {
  for (double v : values)
    if (!finiteAsFloat(v))
      ctx.fail(nodeName(ctx, index) + " has a non-finite transform (" + property + ")");
}

// glTF 2.0 §3.5.2: either a column-major matrix or T·R·S, R a unit quaternion (x, y, z, w).
glm::dmat4 localMatrix(const Context& ctx, int index) {
  const tinygltf::Node& n = ctx.model.nodes[index];
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) ctx.fail(nodeName(ctx, index) + ": matrix needs 16 numbers");
    requireFinite(ctx, index, n.matrix, "matrix");
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[4 * c + r];
    return m;
  }
  glm::dmat4 m(1.0);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) ctx.fail(nodeName(ctx, index) + ": translation needs 3 numbers");
    requireFinite(ctx, index, n.translation, "translation");
    m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) ctx.fail(nodeName(ctx, index) + ": rotation needs 4 numbers");
    requireFinite(ctx, index, n.rotation, "rotation");
    glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 0.0) || !std::isfinite(len))
      ctx.fail(nodeName(ctx, index) + " has an invalid rotation (zero quaternion)");
    m *= glm::mat4_cast(q / len);
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) ctx.fail(nodeName(ctx, index) + ": scale needs 3 numbers");
    requireFinite(ctx, index, n.scale, "scale");
    m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  }
  return m;
}

}  // namespace

void validateNodeGraph(const Context& ctx) {
  const auto& nodes = ctx.model.nodes;
  const size_t count = nodes.size();
  std::vector<int> parent(count, -1);
  for (size_t i = 0; i < count; ++i) {
    for (int c : nodes[i].children) {
      if (c < 0 || static_cast<size_t>(c) >= count)
        ctx.fail(nodeName(ctx, static_cast<int>(i)) + " has child " + std::to_string(c) +
                 ", which does not exist");
    }
  }
  // Iterative depth-first search (a deep file must not overflow the stack); a child found on
  // the current path closes a cycle.
  enum : uint8_t { kUnseen, kOnPath, kDone };
  std::vector<uint8_t> state(count, kUnseen);
  std::vector<std::pair<int, size_t>> path;
  for (size_t start = 0; start < count; ++start) {
    if (state[start] != kUnseen) continue;
    path.emplace_back(static_cast<int>(start), 0);
    state[start] = kOnPath;
    while (!path.empty()) {
      auto& [node, next] = path.back();
      const auto& children = nodes[node].children;
      if (next == children.size()) {
        state[node] = kDone;
        path.pop_back();
        continue;
      }
      const int child = children[next++];
      if (state[child] == kOnPath)
        ctx.fail("node hierarchy has a cycle: " + nodeName(ctx, child) + " is its own ancestor");
      if (state[child] == kUnseen) {
        state[child] = kOnPath;
        path.emplace_back(child, 0);
      }
    }
  }
  for (size_t i = 0; i < count; ++i) {
    for (int c : nodes[i].children) {
      if (parent[c] >= 0)
        ctx.fail(nodeName(ctx, c) + " has two parents (" + std::to_string(parent[c]) + " and " +
                 std::to_string(i) + ")");
      parent[c] = static_cast<int>(i);
    }
  }
}

std::vector<int> sceneRoots(const Context& ctx) {
  const auto& model = ctx.model;
  std::vector<int> roots;
  if (model.scenes.empty()) {
    std::vector<bool> isChild(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children) isChild[c] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }
  const int chosen = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (static_cast<size_t>(chosen) >= model.scenes.size())
    ctx.fail("default scene " + std::to_string(chosen) + " does not exist");
  for (int n : model.scenes[chosen].nodes) {
    if (n < 0 || static_cast<size_t>(n) >= model.nodes.size())
      ctx.fail("scene " + std::to_string(chosen) + " refers to node " + std::to_string(n) +
               ", which does not exist");
    roots.push_back(n);
  }
  return roots;
}

void walkNodes(const Context& ctx, const std::vector<int>& roots,
               const std::function<void(int, const glm::dmat4&)>& visit) {
  struct Pending {
    int node;
    glm::dmat4 parentWorld;
  };
  std::vector<Pending> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  while (!stack.empty()) {
    Pending p = stack.back();
    stack.pop_back();
    const glm::dmat4 world = p.parentWorld * localMatrix(ctx, p.node);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!finiteAsFloat(world[c][r]))
          ctx.fail(nodeName(ctx, p.node) + " has a non-finite transform (world matrix overflows)");
    visit(p.node, world);
    const auto& children = ctx.model.nodes[p.node].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, world});
  }
}

}  // namespace quartet::gltf
