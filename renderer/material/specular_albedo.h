#pragma once
// Directional albedo of the glTF dielectric specular layer (GGX, height-correlated Smith G2,
// Schlick Fresnel), for the energy-conserving diffuse coupling of Kelemen & Szirmay-Kalos 2001
// ("A Microfacet Based Coupled Specular-Matte BRDF Model with Importance Sampling", Eq. 5; also
// Kulla & Conty 2017, "Revisiting Physically Based Shading at Imageworks"):
//   f_diffuse = ρ/π · (1 − E(μo)) (1 − E(μi)) / (1 − Ē),   Ē = 2∫₀¹ E(μ) μ dμ,
// whose albedo is ρ(1 − E(μo)), so specular + diffuse albedo = E_true + ρ(1 − E) ≤ 1 whenever
// the tabulated E bounds the true specular albedo from above, and which is symmetric in (μo, μi).
// Schlick's F = F0 + (F90 − F0)(1 − wo·h)^5 is linear in (F0, F90), so
//   E(μ) = F0 A(μ) + (F90 − F0) B(μ),
//   A(μ) = ∫ D G2 / (4 μo μi) μi dωi,   B(μ) = ∫ (1 − wo·h)^5 D G2 / (4 μo μi) μi dωi,
// and two tables over (μ, α) cover every F0 ≤ F90 and specular colour.
#include <cmath>
#include <vector>

#include "material/specular_albedo_table.h"
#include "math/vec.h"

namespace quartet {

struct SpecularAlbedo {
  float a = 0.f;  // albedo with F = 1
  float b = 0.f;  // albedo with F = (1 − wo·h)^5
  // Needs F0 ≤ F90 (both coefficients non-negative) for the table's upper bound to carry over.
  vec3 withFresnel(vec3 f0, vec3 f90) const { return f0 * a + (f90 - f0) * b; }
};

// Table coordinates in [0, 1]: a blend of log spacing (E has a dip of width ~α at μ ~ α, so
// grazing angles and narrow lobes need relative resolution) and √ spacing (for the smooth
// Fresnel fall-off up to μ = 1). Templated so the generator can invert it in double.
template <typename T>
T specularAlbedoCoord(T x, T xMin, T logWeight) {
  x = x < xMin ? xMin : (x > T(1) ? T(1) : x);
  return logWeight * std::log(x / xMin) / std::log(T(1) / xMin) + (T(1) - logWeight) * std::sqrt(x);
}
inline constexpr float kAlbedoMuMin = 1e-6f, kAlbedoMuLogWeight = 0.6f;
inline constexpr float kAlbedoAlphaMin = 1e-3f, kAlbedoAlphaLogWeight = 0.5f;

namespace specular_albedo_detail {
inline void locate(float s, int n, int* i0, float* t) {
  float x = glm::clamp(s, 0.f, 1.f) * static_cast<float>(n - 1);
  int i = glm::min(static_cast<int>(x), n - 2);
  *i0 = i;
  *t = x - static_cast<float>(i);
}
}  // namespace specular_albedo_detail

// Bilinear lookup at μ = cos θ and GGX alpha.
inline SpecularAlbedo specularAlbedo(float mu, float alpha) {
  using specular_albedo_detail::locate;
  constexpr int n = kSpecularAlbedoTableSize;
  int iu, ir;
  float tu, tr;
  locate(specularAlbedoCoord(mu, kAlbedoMuMin, kAlbedoMuLogWeight), n, &iu, &tu);
  locate(specularAlbedoCoord(alpha, kAlbedoAlphaMin, kAlbedoAlphaLogWeight), n, &ir, &tr);
  const auto& t = kSpecularAlbedoTable;
  auto lerp2 = [&](int c) {
    float lo = glm::mix(t[ir][iu][c], t[ir][iu + 1][c], tu);
    float hi = glm::mix(t[ir + 1][iu][c], t[ir + 1][iu + 1][c], tu);
    return glm::mix(lo, hi, tr);
  };
  return {lerp2(0), lerp2(1)};
}

// Ē(α) = 2∫ E(μ, α) μ dμ of the interpolated table. The μ coordinate does not depend on α, so
// the average of the bilinear interpolant is exactly the linear interpolation of the per-row
// averages the generator stored.
inline SpecularAlbedo specularAlbedoAverage(float alpha) {
  using specular_albedo_detail::locate;
  int ir;
  float tr;
  locate(specularAlbedoCoord(alpha, kAlbedoAlphaMin, kAlbedoAlphaLogWeight),
         kSpecularAlbedoTableSize, &ir, &tr);
  const auto& m = kSpecularAlbedoAverage;
  return {glm::mix(m[ir][0], m[ir + 1][0], tr), glm::mix(m[ir][1], m[ir + 1][1], tr)};
}

// The quantities the table holds, by an n×n product rule over the visible-normal sample space
// (the estimand F·G2/G1(wo) is smooth there and vanishes at the horizon). Not for the hot path.
SpecularAlbedo integrateSpecularAlbedo(float mu, float alpha, int n);

// μ and α of table node i (inverse of specularAlbedoCoord at i/(N−1)).
double specularAlbedoNodeMu(int i);
double specularAlbedoNodeAlpha(int r);

// Regenerates the table: node values by integrateSpecularAlbedo(·, ·, nodeQuadrature), then
// raised until the bilinear interpolant is ≥ the quadrature at checksPerAxis² points inside every
// cell (so the diffuse coupling never gains energy from interpolation error), then the per-row
// averages. `values` is [r][i][2] flattened, `averages` [r][2]. Takes tens of seconds.
struct SpecularAlbedoTableData {
  std::vector<float> values;
  std::vector<float> averages;
};
SpecularAlbedoTableData buildSpecularAlbedoTable(int nodeQuadrature, int checkQuadrature,
                                                 int checksPerAxis);

}  // namespace quartet
