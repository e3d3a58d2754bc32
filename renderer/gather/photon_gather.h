#pragma once
// The exact hit-set test of method.md §1 and a photon's contribution to one measurement point.
// The normal convention (facing normals) is explained in camera/hit_key.h.
#include <cstddef>

#include "camera/hit_key.h"
#include "camera/measurement_points.h"
#include "gather/hash_grid.h"
#include "material/bsdf_world.h"

namespace quartet {

// (k, j) ∈ G(X) for a photon at photonPos with facing normal photonNg (facingNormal(ng, wi)
// with wi towards y_{k−1}; for a LightVertex, hit->frontFace ? hit->ng : −hit->ng), at depth k:
// keyInHitSet (camera/hit_key.h) on points.keys[j]. The caller applies k ≥ k_min
// (minPhotonDepth) and skips delta vertices.
inline bool inHitSet(const MeasurementPoints& points, size_t j, vec3 photonPos, vec3 photonNg,
                     int k, int maxDepth) {
  return keyInHitSet(points.keys[j], photonPos, photonNg, k, maxDepth);
}

// Calls f(uint32_t j) for every measurement point j with (k, j) ∈ G(X), in the grid's
// candidate order (level by level, increasing j within a level: the same for any thread count).
// The grid must have been built from these points' keys as they are now.
template <class F>
void forEachHit(const HashGrid& grid, const MeasurementPoints& points, vec3 photonPos,
                vec3 photonNg, int k, int maxDepth, F&& f) {
  const HitKey* keys = points.keys.data();
  grid.forEachCandidate(photonPos, [&](uint32_t j) {
    if (keyInHitSet(keys[j], photonPos, photonNg, k, maxDepth)) f(j);
  });
}

// F_j's term for one photon (method.md §3.5): W_j f_j(wo_j, wi) β · |wi·ns| / |wi·ng|, with wi
// the photon's unit direction towards y_{k−1} and β its flux.
//
// Why not W_j f β alone (pbrt's SPPM): a photon's flux is deposited per unit *geometric* area,
// so the density estimate Σ β/(π r²) approximates L_i |wi·ng| dω, while the measurement, like
// the path tracer, integrates f L_i |wi·ns| dω. The ratio is exactly 1 on flat-shaded surfaces
// and keeps SPPM and the path tracer in agreement on smooth-shaded ones. bsdfEvalWorld returns
// f |wi·ns| in Radiance mode (with the leak rule), so one division by |wi·ng| gives the term.
inline vec3 photonContribution(const MeasurementPoints& points, size_t j, vec3 wiPhoton,
                               vec3 beta) {
  const HitKey& key = points.keys[j];
  const float cosGeometric = std::fabs(glm::dot(wiPhoton, key.facingNormal));
  if (!(cosGeometric > 0.f)) return vec3(0.f);
  const MeasurementPoint& m = points.points[j];
  const vec3 fCos = bsdfEvalWorld(points.bsdf(j), key.geometricNormal(), m.shading(), m.wo,
                                  wiPhoton, TransportMode::Radiance);
  return m.weight * fCos * beta / cosGeometric;
}

}  // namespace quartet
