#include "camera/ray_differential.h"

#include "scene/placed_triangle.h"

namespace quartet {
namespace {

vec3 normalizedDerivative(vec3 v, vec3 dv) {
  const float vv = glm::dot(v, v);
  return (vv * dv - glm::dot(v, dv) * v) / (vv * std::sqrt(vv));
}

}  // namespace

RayDifferential cameraRayDifferential(const Camera& camera, vec3 unnormalizedDir, int width,
                                      int height) {
  const float tanHalf = std::tan(0.5f * camera.yfov);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  // One pixel moves s by 1/width (1/height); generateRay maps s to 2 s tanHalf (× aspect).
  const vec3 dDx = (2.f * tanHalf * aspect / static_cast<float>(width)) * camera.right;
  const vec3 dDy = (-2.f * tanHalf / static_cast<float>(height)) * camera.up;
  RayDifferential rd;
  rd.dddx = normalizedDerivative(unnormalizedDir, dDx);
  rd.dddy = normalizedDerivative(unnormalizedDir, dDy);
  return rd;
}

void transferDifferential(RayDifferential* rd, vec3 d, float t, vec3 ng) {
  float cosine = glm::dot(d, ng);
  if (std::fabs(cosine) < kMinTransferCos) cosine = std::copysign(kMinTransferCos, cosine);
  const vec3 px = rd->dpdx + t * rd->dddx, py = rd->dpdy + t * rd->dddy;
  rd->dpdx = px - (glm::dot(px, ng) / cosine) * d;
  rd->dpdy = py - (glm::dot(py, ng) / cosine) * d;
}

void shadingNormalDifferential(const Scene& scene, const SurfaceHit& hit, const RayDifferential& rd,
                               vec3* dndx, vec3* dndy) {
  *dndx = *dndy = vec3(0.f);
  const PlacedTriangle tri = placedTriangle(scene, hit.instance, hit.triangle);
  const vec3 n0 = tri.n[0], n1 = tri.n[1], n2 = tri.n[2];
  const vec3 dn1 = n1 - n0, dn2 = n2 - n0;
  if (isBlack(dn1) && isBlack(dn2)) return;  // flat shading: ns is constant over the triangle
  const vec3 p0 = tri.p[0];
  const vec3 e1 = tri.p[1] - p0, e2 = tri.p[2] - p0;
  const float a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
  const float det = a * c - b * b;
  if (!(det > 0.f)) return;
  // Unnormalized interpolated normal at the hit, recovered from ns's barycentrics.
  const vec3 rel = hit.p - p0;
  const float r1 = glm::dot(rel, e1), r2 = glm::dot(rel, e2);
  const float b1 = (c * r1 - b * r2) / det, b2 = (a * r2 - b * r1) / det;
  vec3 N = (1.f - b1 - b2) * n0 + b1 * n1 + b2 * n2;
  const float len = glm::length(N);
  if (!(len > 0.f) || !std::isfinite(len)) return;
  // makeSurfaceHit turns ns to ng's side; the derivative turns with it.
  const float sign = glm::dot(N, hit.ng) < 0.f ? -1.f : 1.f;
  const vec3 ns = sign * N / len;
  auto derivative = [&](vec3 dp) {
    const float q1 = glm::dot(dp, e1), q2 = glm::dot(dp, e2);
    const float db1 = (c * q1 - b * q2) / det, db2 = (a * q2 - b * q1) / det;
    const vec3 dN = sign * (db1 * dn1 + db2 * dn2);
    return (dN - glm::dot(ns, dN) * ns) / len;
  };
  *dndx = derivative(rd.dpdx);
  *dndy = derivative(rd.dpdy);
}

void reflectDifferential(RayDifferential* rd, vec3 d, vec3 n, vec3 dndx, vec3 dndy) {
  const float dn = glm::dot(d, n);
  auto reflect = [&](vec3 dd, vec3 dnd) {
    const float dDn = glm::dot(dd, n) + glm::dot(d, dnd);
    return dd - 2.f * (dn * dnd + dDn * n);
  };
  rd->dddx = reflect(rd->dddx, dndx);
  rd->dddy = reflect(rd->dddy, dndy);
}

void refractDifferential(RayDifferential* rd, vec3 d, vec3 dt, vec3 n, vec3 dndx, vec3 dndy,
                         float eta) {
  if (glm::dot(d, n) > 0.f) {
    n = -n;
    dndx = -dndx;
    dndy = -dndy;
  }
  const float dn = glm::dot(d, n);
  const float ct = glm::max(-glm::dot(dt, n), 1e-4f);
  const float k = -eta * dn - ct;
  const float dkScale = -(eta + eta * eta * dn / ct);
  auto refract = [&](vec3 dd, vec3 dnd) {
    const float dDn = glm::dot(dd, n) + glm::dot(d, dnd);
    return eta * dd + (dkScale * dDn) * n + k * dnd;
  };
  rd->dddx = refract(rd->dddx, dndx);
  rd->dddy = refract(rd->dddy, dndy);
}

}  // namespace quartet
