#pragma once
// Isotropic GGX / Trowbridge–Reitz microfacet distribution in the local frame (z = macro normal),
// with the Smith height-correlated masking-shadowing term and visible-normal sampling.
// References: Walter et al. 2007 ("Microfacet Models for Refraction through Rough Surfaces"),
// Heitz 2014 ("Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs"),
// Heitz 2018 ("Sampling the GGX Distribution of Visible Normals", JCGT 7(4)).
#include "math/vec.h"

namespace quartet {

// Below this |cos θ| a direction counts as grazing and every lobe returns 0: it keeps tan²θ and
// 1/cos θ finite in float, and the excluded set has measure zero.
inline constexpr float kMinCosTheta = 1e-6f;

// D(m) = α² / (π (cos²θm (α² − 1) + 1)²), Walter 2007 Eq. 33. The denominator is ≥ α⁴, so D is
// finite for α ≥ kDeltaAlpha.
inline float ggxD(vec3 m, float alpha) {
  if (m.z <= 0.f) return 0.f;
  float a2 = alpha * alpha;
  float t = m.z * m.z * (a2 - 1.f) + 1.f;
  return a2 / (kPi * t * t);
}

// Smith Λ for GGX, Heitz 2014 Eq. 86: Λ = (√(1 + α² tan²θ) − 1)/2, written as x/(2(√(1+x)+1))
// to avoid cancellation when α tan θ is small.
inline float ggxLambda(vec3 w, float alpha) {
  float z2 = w.z * w.z;
  if (z2 <= 0.f) return kInfinity;
  float x = alpha * alpha * glm::max(1.f - z2, 0.f) / z2;
  return x / (2.f * (std::sqrt(1.f + x) + 1.f));
}

inline float ggxG1(vec3 w, float alpha) {
  return 1.f / (1.f + ggxLambda(w, alpha));
}

// Height-correlated masking-shadowing, Heitz 2014 Eq. 99 (reflection form; also used for
// transmission, where it is the usual approximation of the correlated form).
inline float ggxG2(vec3 wo, vec3 wi, float alpha) {
  return 1.f / (1.f + ggxLambda(wo, alpha) + ggxLambda(wi, alpha));
}

// Density of visible normals seen from wo (wo.z > 0), Heitz 2018 Eq. 1:
// D_wo(m) = G1(wo) max(0, wo·m) D(m) / wo.z.
inline float ggxVisibleNormalPdf(vec3 wo, vec3 m, float alpha) {
  float cosOM = glm::dot(wo, m);
  if (cosOM <= 0.f || wo.z <= 0.f) return 0.f;
  return ggxG1(wo, alpha) * cosOM * ggxD(m, alpha) / wo.z;
}

// Samples m ∝ D_wo(m) for wo.z > 0: Heitz 2018, Listing 1 (stretch wo to the α = 1
// configuration, sample the projected hemisphere as a disk warped towards wo, unstretch).
inline vec3 sampleGgxVisibleNormal(vec3 wo, float alpha, vec2 u) {
  vec3 vh = glm::normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
  float lenSq = vh.x * vh.x + vh.y * vh.y;
  vec3 t1 = lenSq > 0.f ? vec3(-vh.y, vh.x, 0.f) / std::sqrt(lenSq) : vec3(1.f, 0.f, 0.f);
  vec3 t2 = glm::cross(vh, t1);
  float r = std::sqrt(u.x);
  float phi = 2.f * kPi * u.y;
  float p1 = r * std::cos(phi);
  float p2 = r * std::sin(phi);
  float s = 0.5f * (1.f + vh.z);
  p2 = (1.f - s) * safeSqrt(1.f - p1 * p1) + s * p2;
  vec3 nh = p1 * t1 + p2 * t2 + safeSqrt(1.f - p1 * p1 - p2 * p2) * vh;
  return glm::normalize(vec3(alpha * nh.x, alpha * nh.y, glm::max(nh.z, 0.f)));
}

inline vec3 reflectAbout(vec3 w, vec3 m) {
  return 2.f * glm::dot(w, m) * m - w;
}

}  // namespace quartet
