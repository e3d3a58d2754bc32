#include "scene/gltf_instancing.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene/gltf_accessors.h"

namespace quartet::gltf {
namespace {

// The accessor an attribute names, or -1 when absent; fails when it is not an index.
int attributeAccessor(const Context& ctx, const tinygltf::Value& attributes, const char* name,
                      const std::string& where) {
  if (!attributes.Has(name)) return -1;
  const tinygltf::Value& v = attributes.Get(name);
  if (!v.IsNumber() && !v.IsInt())
    ctx.fail(where + ": attribute " + name + " must be an accessor index");
  return v.GetNumberAsInt();
}

}  // namespace

std::vector<glm::dmat4> gpuInstanceMatrices(const Context& ctx, int nodeIndex) {
  const tinygltf::Node& node = ctx.model.nodes[nodeIndex];
  const auto ext = node.extensions.find(kGpuInstancing);
  if (ext == node.extensions.end()) return {};
  const std::string where = describeObject("node", nodeIndex, node.name) + " " + kGpuInstancing;
  if (!ext->second.IsObject() || !ext->second.Has("attributes") ||
      !ext->second.Get("attributes").IsObject())
    ctx.fail(where + " has no attributes object");
  const tinygltf::Value& attributes = ext->second.Get("attributes");
  const int t = attributeAccessor(ctx, attributes, "TRANSLATION", where);
  const int r = attributeAccessor(ctx, attributes, "ROTATION", where);
  const int s = attributeAccessor(ctx, attributes, "SCALE", where);
  if (t < 0 && r < 0 && s < 0)
    ctx.fail(where + " has none of TRANSLATION, ROTATION, SCALE (instances need at least one)");
  const std::vector<vec3> translations =
      t >= 0 ? readFloatVec3(ctx, t, where + " TRANSLATION") : std::vector<vec3>{};
  const std::vector<glm::dquat> rotations =
      r >= 0 ? readRotations(ctx, r, where + " ROTATION") : std::vector<glm::dquat>{};
  const std::vector<vec3> scales =
      s >= 0 ? readFloatVec3(ctx, s, where + " SCALE") : std::vector<vec3>{};
  size_t count = 0;
  for (size_t n : {translations.size(), rotations.size(), scales.size()}) {
    if (n == 0) continue;
    if (count != 0 && n != count)
      ctx.fail(where + ": TRANSLATION, ROTATION and SCALE must have one value per instance, have " +
               std::to_string(translations.size()) + ", " + std::to_string(rotations.size()) +
               ", " + std::to_string(scales.size()));
    count = n;
  }
  const bool hasT = !translations.empty(), hasR = !rotations.empty(), hasS = !scales.empty();
  std::vector<glm::dmat4> out(count);
  for (size_t i = 0; i < count; ++i) {
    glm::dmat4 m(1.0);
    if (hasT) m = glm::translate(m, glm::dvec3(translations[i]));
    if (hasR) m *= glm::mat4_cast(rotations[i]);
    if (hasS) m = glm::scale(m, glm::dvec3(scales[i]));
    out[i] = m;
  }
  return out;
}

namespace {

// An accessor's element count as far as its buffer view can back it: a count the file cannot hold
// is the accessor reader's error to report, not a size to estimate memory from.
size_t backedCount(const Context& ctx, int accessor) {
  const tinygltf::Accessor& a = ctx.model.accessors[accessor];
  if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= ctx.model.bufferViews.size())
    return a.count;
  const int component = tinygltf::GetComponentSizeInBytes(a.componentType);
  const int components = tinygltf::GetNumComponentsInType(a.type);
  if (component <= 0 || components <= 0) return 0;
  return std::min<size_t>(a.count, ctx.model.bufferViews[a.bufferView].byteLength /
                                       (size_t(component) * size_t(components)));
}

}  // namespace

size_t meshTriangleCount(const Context& ctx, int meshIndex) {
  size_t triangles = 0;
  for (const tinygltf::Primitive& p : ctx.model.meshes[meshIndex].primitives) {
    const int a = p.indices >= 0                   ? p.indices
                  : p.attributes.count("POSITION") ? p.attributes.at("POSITION")
                                                   : -1;
    if (a < 0 || static_cast<size_t>(a) >= ctx.model.accessors.size()) continue;
    triangles += backedCount(ctx, a) / 3;  // strips and fans: at most this many
  }
  return triangles;
}

size_t meshVertexCount(const Context& ctx, int meshIndex) {
  size_t vertices = 0;
  for (const tinygltf::Primitive& p : ctx.model.meshes[meshIndex].primitives) {
    const auto it = p.attributes.find("POSITION");
    if (it == p.attributes.end() || it->second < 0 ||
        static_cast<size_t>(it->second) >= ctx.model.accessors.size())
      continue;
    vertices += backedCount(ctx, it->second);
  }
  return vertices;
}

}  // namespace quartet::gltf
