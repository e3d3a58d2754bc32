#pragma once
// Ray differentials (Igehy 1999, "Tracing Ray Differentials"): the derivatives of a ray's origin
// and unit direction with respect to the image-plane coordinates (x, y) in pixels, carried
// through transfer to a surface and through perfect reflection and refraction. At the first
// non-delta vertex they give the pixel footprint, the initial SPPM radius (method.md §2.1).
//
// Refraction is differentiated exactly (no approximation); curved delta surfaces contribute
// through the derivative of the interpolated shading normal, so a convex mirror widens the
// footprint as it should.
#include "material/surface_hit.h"
#include "math/vec.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace quartet {

struct RayDifferential {
  vec3 dpdx{0.f}, dpdy{0.f};  // ∂o/∂x, ∂o/∂y
  vec3 dddx{0.f}, dddy{0.f};  // ∂d/∂x, ∂d/∂y (d unit)
};

// |cos| between the ray and the surface below which transfer treats the hit as this grazing.
// It bounds a footprint at 1/kMinTransferCos times the perpendicular one, so one grazing pixel
// does not give a disc that spans the scene (and the hash grid's cells stay small).
inline constexpr float kMinTransferCos = 0.02f;

// The differentials of camera.generateRay at any film position, per pixel of a w × h image.
// A pinhole has ∂o = 0; for the unnormalized D = forward + sx·right + sy·up,
// ∂(D/|D|) = ((D·D) ∂D − (D·∂D) D) / |D|³ (Igehy 1999 Eq. 8).
RayDifferential cameraRayDifferential(const Camera& camera, vec3 unnormalizedDir, int width,
                                      int height);

// Unnormalized direction generateRay(s, aspect) normalizes, for cameraRayDifferential.
inline vec3 cameraRayDirection(const Camera& camera, vec2 s, float imageAspect) {
  const float tanHalf = std::tan(0.5f * camera.yfov);
  return camera.forward + ((2.f * s.x - 1.f) * tanHalf * imageAspect) * camera.right +
         ((1.f - 2.f * s.y) * tanHalf) * camera.up;
}

// Transfer to the hit at distance t along unit d on the plane with normal ng (Igehy Eq. 10):
// ∂p' = ∂p + t ∂d + ∂t d with ∂t = −((∂p + t ∂d)·ng)/(d·ng), so ∂p' lies in the tangent plane.
void transferDifferential(RayDifferential* rd, vec3 d, float t, vec3 ng);

// ∂ns/∂x and ∂ns/∂y of the hit's interpolated shading normal, from the positional
// differentials (which lie in the triangle's plane after transfer): ∂p = ∂b1 e1 + ∂b2 e2
// solved for the barycentrics, then ∂N = ∂b1 (n1 − n0) + ∂b2 (n2 − n0) and
// ∂(N/|N|) = (∂N − (ns·∂N) ns)/|N|. Zero for flat-shaded triangles.
void shadingNormalDifferential(const Scene& scene, const SurfaceHit& hit, const RayDifferential& rd,
                               vec3* dndx, vec3* dndy);

// Mirror reflection d' = d − 2(d·n)n about the shading normal (Igehy Eq. 14):
// ∂d' = ∂d − 2[(d·n) ∂n + ∂(d·n) n], ∂(d·n) = ∂d·n + d·∂n.
void reflectDifferential(RayDifferential* rd, vec3 d, vec3 n, vec3 dndx, vec3 dndy);

// Refraction from unit d into unit dt through the shading normal n with relative index
// eta = η_i/η_t (Igehy Eq. 15–16, rederived): with n turned to face d (d·n < 0), c_t = −dt·n,
// dt = η d + k n, k = −η (d·n) − c_t, so ∂dt = η ∂d + ∂k n + k ∂n with
// ∂k = −(η + η² (d·n)/c_t) ∂(d·n), from c_t² = 1 − η²(1 − (d·n)²).
void refractDifferential(RayDifferential* rd, vec3 d, vec3 dt, vec3 n, vec3 dndx, vec3 dndy,
                         float eta);

// Pixel footprint radius at a surface reached by transfer: half the larger positional
// differential (they already lie in the tangent plane).
inline float footprintRadius(const RayDifferential& rd) {
  return 0.5f * std::sqrt(glm::max(glm::dot(rd.dpdx, rd.dpdx), glm::dot(rd.dpdy, rd.dpdy)));
}

}  // namespace quartet
