#include "scene/gltf_geometry.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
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

// Blocks of this many elements per task: large meshes (the 2 M-triangle floors users export) use
// both cores, small ones stay on the calling thread.
constexpr size_t kParallelGrain = 1u << 15;

// The vertices in world space; fails naming the first that is not finite there.
std::vector<vec3> placePositions(const Context& ctx, const std::vector<vec3>& local,
                                 const glm::dmat4& world, const std::string& what) {
  std::vector<vec3> positions(local.size());
  std::atomic<size_t> firstBad{local.size()};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, local.size(), kParallelGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i < r.end(); ++i) {
                        positions[i] = vec3(world * glm::dvec4(glm::dvec3(local[i]), 1.0));
                        if (!isFinite(positions[i])) {
                          size_t seen = firstBad.load();
                          while (i < seen && !firstBad.compare_exchange_weak(seen, i)) {
                          }
                        }
                      }
                    });
  if (firstBad.load() < local.size())
    ctx.fail(what + ": POSITION " + std::to_string(firstBad.load()) +
             " is not finite in world space");
  return positions;
}

// The triangles of non-zero, finite area (the renderer divides by area), in order; counts the
// others into *degenerate.
std::vector<uvec3> nonDegenerate(const std::vector<uvec3>& tris, const std::vector<vec3>& positions,
                                 size_t* degenerate) {
  std::vector<uint8_t> keep(tris.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tris.size(), kParallelGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t k = r.begin(); k < r.end(); ++k) {
                        const uvec3 t = tris[k];
                        const glm::dvec3 p0(positions[t.x]), p1(positions[t.y]), p2(positions[t.z]);
                        const float area =
                            static_cast<float>(0.5 * glm::length(glm::cross(p1 - p0, p2 - p0)));
                        keep[k] = area > 0.f && std::isfinite(area);
                      }
                    });
  std::vector<uvec3> kept;
  kept.reserve(tris.size());
  for (size_t k = 0; k < tris.size(); ++k) {
    if (keep[k])
      kept.push_back(tris[k]);
    else
      ++*degenerate;
  }
  return kept;
}

// Appends one unit normal per vertex: the stored one transformed, or where it is missing, zero,
// NaN or infinite (also after the transform) the area-weighted sum of the kept triangles' face
// normals (|cross| = 2·area), counted into *repaired when a stored one was replaced. The face
// sums are only formed when some vertex needs them, in triangle order.
void appendNormals(Scene& s, const std::vector<vec3>& normalsIn, const NormalTransform& transform,
                   const std::vector<uvec3>& kept, const std::vector<vec3>& positions,
                   size_t* repaired) {
  const size_t count = positions.size(), first = s.normals.size();
  s.normals.resize(first + count);
  std::vector<uint8_t> missing(count, 1);
  std::atomic<size_t> bad{0};
  if (!normalsIn.empty())
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, kParallelGrain),
                      [&](const tbb::blocked_range<size_t>& r) {
                        size_t local = 0;
                        for (size_t i = r.begin(); i < r.end(); ++i) {
                          const glm::dvec3 n = transform.apply(normalsIn[i]);
                          const double len = glm::length(n);
                          if (!(len > 0.0) || !std::isfinite(len)) {
                            ++local;
                            continue;
                          }
                          s.normals[first + i] = vec3(n / len);
                          missing[i] = 0;
                        }
                        bad += local;
                      });
  if (!normalsIn.empty()) *repaired += bad.load();
  if (!normalsIn.empty() && bad.load() == 0) return;
  std::vector<glm::dvec3> faceSum(count, glm::dvec3(0.0));
  for (const uvec3& t : kept) {
    const glm::dvec3 p0(positions[t.x]), p1(positions[t.y]), p2(positions[t.z]);
    const glm::dvec3 c = glm::cross(p1 - p0, p2 - p0);
    faceSum[t.x] += c;
    faceSum[t.y] += c;
    faceSum[t.z] += c;
  }
  for (size_t i = 0; i < count; ++i) {
    if (!missing[i]) continue;
    const double len = glm::length(faceSum[i]);
    // A vertex only on degenerate triangles (or on exactly opposing faces) has no direction.
    s.normals[first + i] =
        len > 0.0 && std::isfinite(len) ? vec3(faceSum[i] / len) : vec3(0.f, 0.f, 1.f);
  }
}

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

  const std::vector<vec3> positions = placePositions(ctx, local, world, what);
  const NormalTransform normalTransform(world);
  // A mirroring transform reverses the winding; swapping two corners restores the glTF front
  // face as cross(p1 − p0, p2 − p0).
  if (normalTransform.sign < 0.0)
    for (auto& t : tris) std::swap(t.y, t.z);
  const std::vector<uvec3> kept = nonDegenerate(tris, positions, degenerate);
  if (kept.empty()) return;

  Scene& s = ctx.scene;
  if (s.positions.size() + vertexCount > std::numeric_limits<uint32_t>::max())
    ctx.fail(what + ": the scene exceeds 2^32 vertices");
  const uint32_t base = static_cast<uint32_t>(s.positions.size());
  s.positions.insert(s.positions.end(), positions.begin(), positions.end());
  appendNormals(s, normalsIn, normalTransform, kept, positions, repairedNormals);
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
