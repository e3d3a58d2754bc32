#pragma once
// What the exact hit-set test of method.md §1 reads of a measurement point, packed into 32
// bytes. The camera pass writes one per pixel (MeasurementPoints::keys) and the integrator sets
// its radius each iteration (setKeyRadii); the hash grid and the gather read them in place, so
// a photon's candidates are tested without touching the 64-byte shading records, and a point's
// position and normal are stored once (memory budget: ≤ 300 B per pixel).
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
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "camera/surface_curvature.h"
#include "math/vec.h"
#include "sampling/path_depth.h"

namespace quartet {

// Lower bound on the product of the facing normals (method.md §1).
inline constexpr float kMinNormalAgreement = 0.1f;

// The kernel is a disc, not a ball: a photon must lie within h_j of x_j's tangent plane, so that
// photons on another surface with the same orientation a wall's thickness away — the inner floor
// of a box standing on the floor, the far face of a thin wall — are rejected (a box
// with 2 cm walls leaked a halo onto the floor round its base with h_j = r_j/2). On a flat
// surface the photons of x_j's own plane lie on it to rounding, so h_j = kFlatDiscThickness·r_j
// would do; a curved surface bends away from the plane of x_j's triangle by up to κ(t + e)²/2 at
// distance t (κ and e from camera/surface_curvature.h: the sphere's sag t²/(2R) plus the tilt of a
// chord plane up to e away from the tangent point), so h_j adds that at t = r_j with a margin,
// and never exceeds kMaxDiscThickness·r_j (what the kernel was before).
inline constexpr float kFlatDiscThickness = 0.05f;
inline constexpr float kMaxDiscThickness = 0.5f;
inline constexpr float kCurvatureMargin = 1.5f;

// h_j / r_j for a point of curvature c and radius r.
inline float discThicknessFraction(float r, const SurfaceCurvature& c) {
  if (!(r > 0.f)) return kMaxDiscThickness;
  const float reach = r + c.edge;
  const float bend = kCurvatureMargin * 0.5f * c.curvature * reach * reach / r;
  return std::min(kMaxDiscThickness, kFlatDiscThickness + bend);
}

// ng turned to the side direction w (pointing away from the surface) lies on.
inline vec3 facingNormal(vec3 ng, vec3 w) {
  return glm::dot(ng, w) < 0.f ? -ng : ng;
}

// 32-byte aligned so a key never straddles two cache lines. h_j is stored as a 16-bit fraction
// of kMaxDiscThickness·r_j (resolution 8e-6 r_j), which keeps the key at 32 bytes.
struct alignas(32) HitKey {
  vec3 p{0.f};                   // x_j
  float radius = 0.f;            // r_j (0 until setKeyRadii: such a key contains nothing)
  vec3 facingNormal{0.f};        // x_j's geometric normal turned towards wo_j (above)
  uint16_t deltaDepth : 13 = 0;  // d_j
  uint16_t valid : 1 = 0;        // x_j exists, W_j > 0 and finite, and d_j + 1 ≤ maxDepth
  uint16_t transmits : 1 = 0;    // x_j's BSDF has a transmission lobe
  uint16_t frontFace : 1 = 0;    // the camera path arrived on ng's side: ng = ±facingNormal
  uint16_t thickness = 0;        // h_j = radius · thickness · kThicknessUnit

  static constexpr float kThicknessUnit = kMaxDiscThickness / 65535.f;

  vec3 geometricNormal() const { return frontFace ? facingNormal : -facingNormal; }
  void setRadius(float r, const SurfaceCurvature& c) {
    radius = r;
    thickness =
        static_cast<uint16_t>(std::ceil(discThicknessFraction(r, c) / HitKey::kThicknessUnit));
  }
};
static_assert(sizeof(HitKey) == 32);
static_assert(kMaxDepthLimit < (1 << 13), "HitKey::deltaDepth holds any d_j ≤ maxDepth");

// The geometric part of the test below: photonPos lies in x_j's disc (what the hash grid's
// cells cover).
inline bool keyKernelHolds(const HitKey& key, vec3 photonPos) {
  const vec3 d = photonPos - key.p;
  if (!(glm::dot(d, d) < key.radius * key.radius)) return false;
  const float h = key.radius * (static_cast<float>(key.thickness) * HitKey::kThicknessUnit);
  return std::fabs(glm::dot(d, key.facingNormal)) < h;
}

// (k, j) ∈ G(X) for a photon at photonPos with facing normal photonNg at depth k:
// |y_k − x_j| < r_j, within h_j of x_j's tangent plane (above), facing normals agree
// (see above), k + d_j ≤ maxDepth.
inline bool keyInHitSet(const HitKey& key, vec3 photonPos, vec3 photonNg, int k, int maxDepth) {
  if (!key.valid || k + static_cast<int>(key.deltaDepth) > maxDepth) return false;
  if (!keyKernelHolds(key, photonPos)) return false;
  const float agreement = glm::dot(photonNg, key.facingNormal);
  return agreement > kMinNormalAgreement || (key.transmits && agreement < -kMinNormalAgreement);
}

}  // namespace quartet
