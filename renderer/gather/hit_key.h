#pragma once
// What the exact hit-set test of method.md §1 reads of a measurement point, packed into 32
// bytes. The hash grid keeps one per point, so a photon's candidates are tested without
// touching the ~170-byte MeasurementPoints (one cache line per candidate instead of three).
//
// Normals: the loader winds every triangle so that ng is the glTF front face, which says nothing
// about the side a path arrives from on a double-sided surface. Both sides of the test therefore
// use the *facing* geometric normal: ng turned towards the vertex's own incoming direction (x_j:
// towards the camera path, wo_j; y_k: towards the previous light vertex). A photon and a
// measurement point on the same side of one surface then have facing normals that agree
// (product 1), while a photon on the far side of a thin wall has the opposite one (product −1)
// and is rejected, as it must be: its light cannot reach x_j through an opaque wall. A
// measurement point whose BSDF transmits (rough glass) does receive light from its back side,
// so there the test accepts the opposite orientation too (|product| > 0.1); the BSDF then
// evaluates that photon as transmission.
#include <cmath>
#include <cstdint>

#include "camera/measurement_points.h"
#include "math/vec.h"

namespace quartet {

// Lower bound on the product of the facing normals (method.md §1).
inline constexpr float kMinNormalAgreement = 0.1f;

// A photon must lie within this fraction of r_j of x_j's tangent plane (a disc, not a ball):
// photons on another surface with the same orientation — the inner floor of a box standing on
// the floor, the far wall of a thin room — are rejected however large the radius, while on a
// surface whose radius of curvature R ≥ r_j every photon of the ball lies within r_j²/(2R) ≤
// r_j/2 of the plane and is kept.
inline constexpr float kDiscThickness = 0.5f;

// ng turned to the side direction w (pointing away from the surface) lies on.
inline vec3 facingNormal(vec3 ng, vec3 w) {
  return glm::dot(ng, w) < 0.f ? -ng : ng;
}

// The facing normal of a measurement point: makeSurfaceHit's frontFace says whether the camera
// path arrived on ng's side.
inline vec3 facingNormal(const MeasurementPoint& m) {
  return m.hit.frontFace ? m.hit.ng : -m.hit.ng;
}

// 32-byte aligned so a key never straddles two cache lines.
struct alignas(32) HitKey {
  vec3 p{0.f};
  float radius = 0.f;
  vec3 facingNormal{0.f};
  uint16_t deltaDepth = 0;
  bool valid = false;
  bool transmits = false;
};
static_assert(sizeof(HitKey) == 32);

inline HitKey hitKeyOf(const MeasurementPoint& m, float radius) {
  return {m.hit.p, radius, facingNormal(m), m.deltaDepth, m.valid, m.transmits};
}

// (k, j) ∈ G(X) for a photon at photonPos with facing normal photonNg at depth k:
// |y_k − x_j| < r_j, within kDiscThickness·r_j of x_j's tangent plane, facing normals agree
// (see above), k + d_j ≤ maxDepth.
inline bool keyInHitSet(const HitKey& key, vec3 photonPos, vec3 photonNg, int k, int maxDepth) {
  if (!key.valid || k + static_cast<int>(key.deltaDepth) > maxDepth) return false;
  const vec3 d = photonPos - key.p;
  if (!(glm::dot(d, d) < key.radius * key.radius)) return false;
  if (!(std::fabs(glm::dot(d, key.facingNormal)) < kDiscThickness * key.radius)) return false;
  const float agreement = glm::dot(photonNg, key.facingNormal);
  return agreement > kMinNormalAgreement || (key.transmits && agreement < -kMinNormalAgreement);
}

}  // namespace quartet
