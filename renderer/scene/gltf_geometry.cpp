#include "scene/gltf_geometry.h"

#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include "scene/gltf_accessors.h"
#include "scene/gltf_materials.h"

namespace quartet::gltf {
namespace {

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "points";
    case TINYGLTF_MODE_LINE:
      return "lines";
    case TINYGLTF_MODE_LINE_LOOP:
      return "a line loop";
    case TINYGLTF_MODE_LINE_STRIP:
      return "a line strip";
    default:
      return "an unknown mode";
  }
}

// Index triples of a primitive in glTF's own winding (glTF 2.0 specification, mesh primitive
// topology types: strip triangle i = {v_i, v_{i+1+i%2}, v_{i+2−i%2}}, fan triangle i = {v_{i+1},
// v_{i+2}, v_0}).
std::vector<uvec3> assembleTriangles(const Context& ctx, int mode, const std::vector<uint32_t>& idx,
                                     const std::string& what) {
  std::vector<uvec3> tris;
  const size_t n = idx.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0)
      ctx.fail(what + ": index count " + std::to_string(n) + " is not a multiple of 3");
    tris.reserve(n / 3);
    for (size_t i = 0; i < n; i += 3) tris.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
  } else if (n >= 3) {
    tris.reserve(n - 2);
    for (size_t i = 0; i + 2 < n; ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        tris.emplace_back(idx[i], idx[i + 1 + i % 2], idx[i + 2 - i % 2]);
      else
        tris.emplace_back(idx[i + 1], idx[i + 2], idx[0]);
    }
  }
  return tris;
}

// Normals transform by the inverse transpose of the linear part, which equals the cofactor
// matrix [c1×c2, c2×c0, c0×c1] divided by det; the cofactor form stays defined for singular
// matrices and only the sign of det matters after renormalising.
struct NormalTransform {
  glm::dvec3 col[3];
  double sign;
  explicit NormalTransform(const glm::dmat4& m) {
    glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]);
    col[0] = glm::cross(c1, c2);
    col[1] = glm::cross(c2, c0);
    col[2] = glm::cross(c0, c1);
    sign = glm::dot(c0, col[0]) < 0.0 ? -1.0 : 1.0;
  }
  glm::dvec3 apply(vec3 n) const {
    return sign * (double(n.x) * col[0] + double(n.y) * col[1] + double(n.z) * col[2]);
  }
};

template <typename T>
std::vector<T> readOptional(const Context& ctx, const tinygltf::Primitive& prim, const char* key,
                            size_t vertexCount, const std::string& what,
                            std::vector<T> (*read)(const Context&, int, const std::string&)) {
  auto it = prim.attributes.find(key);
  if (it == prim.attributes.end()) return {};
  std::vector<T> values = read(ctx, it->second, what + " " + key);
  if (values.size() != vertexCount)
    ctx.fail(what + ": " + key + " has " + std::to_string(values.size()) +
             " elements but POSITION has " + std::to_string(vertexCount));
  return values;
}

void appendPrimitive(Context& ctx, const tinygltf::Primitive& prim, const std::string& what,
                     const glm::dmat4& world, size_t* degenerate, size_t* repairedNormals) {
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP)
    ctx.fail(what + " draws " + modeName(mode) + " (mode " + std::to_string(mode) +
             "); only triangles, triangle strips and fans are supported");
  if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
    ctx.fail(what + " has invalid mode " + std::to_string(mode));
  if (!prim.targets.empty()) ctx.warnOnce("morph targets are ignored (base mesh used)");

  auto posIt = prim.attributes.find("POSITION");
  if (posIt == prim.attributes.end()) ctx.fail(what + " has no POSITION attribute");
  const std::vector<vec3> local = readFloatVec3(ctx, posIt->second, what + " POSITION");
  const size_t vertexCount = local.size();
  const std::vector<vec3> normalsIn =
      readOptional<vec3>(ctx, prim, "NORMAL", vertexCount, what, readNormals);
  const std::vector<vec2> uv0 =
      readOptional<vec2>(ctx, prim, "TEXCOORD_0", vertexCount, what, readTexcoords);
  const std::vector<vec2> uv1 =
      readOptional<vec2>(ctx, prim, "TEXCOORD_1", vertexCount, what, readTexcoords);
  const std::vector<vec3> colors =
      readOptional<vec3>(ctx, prim, "COLOR_0", vertexCount, what, readColors);

  std::vector<uint32_t> indices;
  if (prim.indices >= 0) {
    indices = readIndices(ctx, prim.indices, vertexCount, what + " indices");
  } else {
    indices.resize(vertexCount);
    std::iota(indices.begin(), indices.end(), 0u);
  }
  std::vector<uvec3> tris = assembleTriangles(ctx, mode, indices, what);

  std::vector<vec3> positions(vertexCount);
  for (size_t i = 0; i < vertexCount; ++i) {
    positions[i] = vec3(world * glm::dvec4(glm::dvec3(local[i]), 1.0));
    if (!isFinite(positions[i]))
      ctx.fail(what + ": POSITION " + std::to_string(i) + " is not finite in world space");
  }
  const NormalTransform normalTransform(world);
  // A mirroring transform reverses the winding; swapping two corners restores the glTF front
  // face as cross(p1 − p0, p2 − p0).
  if (normalTransform.sign < 0.0)
    for (auto& t : tris) std::swap(t.y, t.z);

  // Drop zero-area triangles (the renderer divides by area) and gather area-weighted face
  // normals, |cross| = 2·area, for vertices whose normal is missing, zero, NaN or infinite.
  std::vector<glm::dvec3> faceSum(vertexCount, glm::dvec3(0.0));
  std::vector<uvec3> kept;
  kept.reserve(tris.size());
  for (const uvec3& t : tris) {
    glm::dvec3 p0(positions[t.x]), p1(positions[t.y]), p2(positions[t.z]);
    glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    float area = static_cast<float>(0.5 * glm::length(c));
    if (!(area > 0.f) || !std::isfinite(area)) {
      ++*degenerate;
      continue;
    }
    kept.push_back(t);
    faceSum[t.x] += c;
    faceSum[t.y] += c;
    faceSum[t.z] += c;
  }
  if (kept.empty()) return;

  Scene& s = ctx.scene;
  if (s.positions.size() + vertexCount > std::numeric_limits<uint32_t>::max())
    ctx.fail(what + ": the scene exceeds 2^32 vertices");
  const uint32_t base = static_cast<uint32_t>(s.positions.size());
  s.positions.insert(s.positions.end(), positions.begin(), positions.end());
  for (size_t i = 0; i < vertexCount; ++i) {
    glm::dvec3 n(0.0);
    if (!normalsIn.empty()) n = normalTransform.apply(normalsIn[i]);
    double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) {
      // A stored normal that is zero or not finite (also after the transform) is repaired with
      // the vertex's geometric normal; a missing one is generated the same way, silently.
      if (!normalsIn.empty()) ++*repairedNormals;
      n = faceSum[i];
      len = glm::length(n);
    }
    // A vertex only on degenerate triangles (or on exactly opposing faces) has no direction.
    s.normals.push_back(len > 0.0 && std::isfinite(len) ? vec3(n / len) : vec3(0.f, 0.f, 1.f));
  }
  // COLOR_0 multiplies the base colour (glTF 2.0 §3.7.2.1); Scene::colors exists once any
  // primitive has it, white for the vertices of the others.
  if (!colors.empty() || !s.colors.empty()) {
    s.colors.resize(s.uv0.size(), vec3(1.f));  // the vertices of earlier primitives
    if (colors.empty())
      s.colors.insert(s.colors.end(), vertexCount, vec3(1.f));
    else
      s.colors.insert(s.colors.end(), colors.begin(), colors.end());
  }
  for (size_t i = 0; i < vertexCount; ++i) {
    vec2 t0 = uv0.empty() ? vec2(0.f) : uv0[i];
    s.uv0.push_back(t0);
    s.uv1.push_back(uv1.empty() ? t0 : uv1[i]);
  }
  const uint32_t material = sceneMaterialFor(ctx, prim.material, what);
  for (const uvec3& t : kept) {
    s.triangles.push_back(t + uvec3(base));
    s.triMaterial.push_back(material);
    s.triLight.push_back(-1);
  }
}

}  // namespace

void appendMeshInstance(Context& ctx, int meshIndex, const glm::dmat4& world,
                        GeometryStats& stats) {
  const tinygltf::Mesh& mesh = ctx.model.meshes[meshIndex];
  const std::string name = describeObject("mesh", meshIndex, mesh.name);
  size_t& degenerate = stats.degenerateByMesh[meshIndex];
  size_t& repaired = stats.repairedNormalsByMesh[meshIndex];
  for (size_t p = 0; p < mesh.primitives.size(); ++p)
    appendPrimitive(ctx, mesh.primitives[p], name + " primitive " + std::to_string(p), world,
                    &degenerate, &repaired);
}

void reportDegenerates(Context& ctx, const GeometryStats& stats) {
  for (const auto& [mesh, count] : stats.degenerateByMesh) {
    if (count == 0) continue;
    ctx.warn(describeObject("mesh", mesh, ctx.model.meshes[mesh].name) + ": dropped " +
             std::to_string(count) + " degenerate (zero-area) triangle" + (count == 1 ? "" : "s"));
  }
  size_t repaired = 0;
  std::string meshes;
  for (const auto& [mesh, count] : stats.repairedNormalsByMesh) {
    if (count == 0) continue;
    repaired += count;
    if (!meshes.empty()) meshes += ", ";
    meshes += describeObject("mesh", mesh, ctx.model.meshes[mesh].name);
  }
  if (repaired > 0)
    ctx.warn("repaired " + std::to_string(repaired) + " zero, NaN or infinite vertex normal" +
             (repaired == 1 ? "" : "s") + " with the geometric normal (" + meshes + ")");
}

}  // namespace quartet::gltf
