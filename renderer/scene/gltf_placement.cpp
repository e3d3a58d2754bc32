#include "scene/gltf_placement.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "io/process_memory.h"
#include "scene/gltf_instancing.h"

namespace quartet::gltf {
namespace {

// Resident bytes per stored triangle, vertex and instance once the BVH is built, fitted from
// below to quartet-render's peak RSS (Debian 12, Embree 3.13, 2026-12-22): 2 M-triangle hall
// with 1 000 instances 307 MB, flattened (22.5 M triangles, 11.3 M vertices) 3.42 GB, and
// 10 000 → 50 000 instances +21 MB. Our arrays are 20 B per triangle and 40 per vertex; Embree
// adds its index and vertex copies and the BVH. From below, so that no scene that fits is refused.
constexpr double kBytesPerStoredTriangle = 100.0;
constexpr double kBytesPerStoredVertex = 52.0;
constexpr double kBytesPerInstance = 520.0;

// |det| small against the product of the columns' lengths (1 for a rotation times any scale that
// keeps every axis): the map (nearly) collapses a direction.
bool nearlySingular(const glm::dmat4& m) {
  const glm::dvec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const double det = glm::dot(c0, glm::cross(c1, c2));
  const double scale = glm::length(c0) * glm::length(c1) * glm::length(c2);
  return !(std::abs(det) > 1e-6 * scale);
}

void extendByInstance(Bounds3* bounds, const Bounds3& local, const Instance& in) {
  for (int corner = 0; corner < 8; ++corner) {
    const vec3 p((corner & 1) ? local.hi.x : local.lo.x, (corner & 2) ? local.hi.y : local.lo.y,
                 (corner & 4) ? local.hi.z : local.lo.z);
    bounds->extend(in.linear * p + in.translation);
  }
}

}  // namespace

void collectDraws(const Context& ctx, int index, const glm::dmat4& world,
                  std::vector<MeshDraw>* draws) {
  const tinygltf::Node& n = ctx.model.nodes[index];
  const std::vector<glm::dmat4> instances = gpuInstanceMatrices(ctx, index);
  if (instances.empty()) {
    draws->push_back({index, n.mesh, world});
    return;
  }
  for (size_t i = 0; i < instances.size(); ++i) {
    const glm::dmat4 placed = world * instances[i];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        if (!(std::abs(placed[c][r]) <= std::numeric_limits<float>::max()))
          ctx.fail(describeObject("node", index, n.name) + ": EXT_mesh_gpu_instancing instance " +
                   std::to_string(i) + " has a non-finite transform");
    draws->push_back({index, n.mesh, placed});
  }
}

void placeDraws(Context& ctx, const std::vector<MeshDraw>& draws, GeometryLayout layout,
                GeometryStats& stats, const LoadProgress* progress) {
  Scene& scene = ctx.scene;
  // Draws an instance can place: Embree traces an instance in the prototype's space, so a
  // (near-)singular transform would hand it invalid rays; such a draw is baked, where its
  // collapsed triangles are dropped as degenerate like any others.
  std::vector<uint32_t> uses(ctx.model.meshes.size(), 0);
  for (const MeshDraw& d : draws)
    if (!nearlySingular(d.world)) ++uses[d.mesh];
  auto instanced = [&](int mesh) { return layout == GeometryLayout::Instanced && uses[mesh] >= 2; };
  auto baked = [&](const MeshDraw& d) { return !instanced(d.mesh) || nearlySingular(d.world); };

  // What will be stored is counted before any of it is allocated: past 32-bit indices the scene
  // cannot be held, past this process's memory it cannot be loaded, and the message says so.
  double bakedTriangles = 0.0, storedVertices = 0.0, instances = 0.0;
  for (const MeshDraw& d : draws) {
    if (!baked(d)) {
      instances += 1.0;
      continue;
    }
    bakedTriangles += double(meshTriangleCount(ctx, d.mesh));
    storedVertices += double(meshVertexCount(ctx, d.mesh));
  }
  for (size_t m = 0; m < uses.size(); ++m)
    if (instanced(static_cast<int>(m))) {
      bakedTriangles += double(meshTriangleCount(ctx, static_cast<int>(m)));
      storedVertices += double(meshVertexCount(ctx, static_cast<int>(m)));
    }
  const char* how = layout == GeometryLayout::Flattened ? " with instances flattened" : "";
  if (bakedTriangles >= double(std::numeric_limits<uint32_t>::max()))
    ctx.fail(std::to_string(uint64_t(bakedTriangles)) + " triangles to store" + how +
             ", more than Quartet can hold (32-bit triangle indices)");
  const double needed = kBytesPerStoredTriangle * bakedTriangles +
                        kBytesPerStoredVertex * storedVertices + kBytesPerInstance * instances;
  if (const double usable = usableMemoryBytes(); needed > usable)
    ctx.fail(std::to_string(uint64_t(bakedTriangles)) + " triangles to store" + how + " and " +
             std::to_string(uint64_t(instances)) + " instances need about " + gigabytes(needed) +
             " of memory, more than the " + gigabytes(usable) + " this process can use");

  // Reserved once: growing the arrays draw by draw copied each of them about twice and faulted
  // in their pages again (a third of a 2 M-triangle load's time went to page faults and memmove).
  const size_t triangles = static_cast<size_t>(bakedTriangles);
  const size_t vertices = static_cast<size_t>(storedVertices);
  for (auto* v : {&scene.positions, &scene.normals}) v->reserve(vertices);
  for (auto* v : {&scene.uv0, &scene.uv1}) v->reserve(vertices);
  scene.triangles.reserve(triangles);
  scene.triMaterial.reserve(triangles);
  scene.triLight.reserve(triangles);

  // Progress by triangles stored, reported every 64 draws (a draw is at most one mesh's worth).
  double stored = 0.0;
  auto advance = [&](int mesh, size_t k) {
    stored += double(meshTriangleCount(ctx, mesh));
    if (progress && k % 64 == 0)
      progress->at("geometry", kLoadGeometryStart + (kLoadLightsStart - kLoadGeometryStart) *
                                                        stored / std::max(bakedTriangles, 1.0));
  };
  for (size_t k = 0; k < draws.size(); ++k) {
    if (!baked(draws[k])) continue;
    appendMeshInstance(ctx, draws[k].mesh, draws[k].world, stats);
    advance(draws[k].mesh, k);
  }
  for (size_t i = 0; i < scene.positions.size(); ++i) scene.bounds.extend(scene.positions[i]);

  // One prototype per mesh drawn more than once, in mesh order.
  std::vector<int32_t> prototypeOf(uses.size(), -1);
  for (size_t m = 0; m < uses.size(); ++m) {
    if (!instanced(static_cast<int>(m))) continue;
    MeshPrototype proto;
    proto.firstTriangle = static_cast<uint32_t>(scene.triangles.size());
    proto.firstVertex = static_cast<uint32_t>(scene.positions.size());
    appendMeshInstance(ctx, static_cast<int>(m), glm::dmat4(1.0), stats);
    advance(static_cast<int>(m), 0);
    proto.triangleCount = static_cast<uint32_t>(scene.triangles.size()) - proto.firstTriangle;
    proto.vertexCount = static_cast<uint32_t>(scene.positions.size()) - proto.firstVertex;
    if (proto.triangleCount == 0) continue;  // every triangle degenerate: nothing to draw
    for (uint32_t v = 0; v < proto.vertexCount; ++v)
      proto.bounds.extend(scene.positions[proto.firstVertex + v]);
    prototypeOf[m] = static_cast<int32_t>(scene.meshes.size());
    scene.meshes.push_back(std::move(proto));
  }
  for (const MeshDraw& d : draws) {
    if (prototypeOf[d.mesh] < 0 || baked(d)) continue;
    scene.instances.push_back(
        makeInstance(mat4(d.world), static_cast<uint32_t>(prototypeOf[d.mesh])));
    extendByInstance(&scene.bounds, scene.meshes[prototypeOf[d.mesh]].bounds,
                     scene.instances.back());
  }
}

}  // namespace quartet::gltf
