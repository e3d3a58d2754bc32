// Smooth and rough dielectric interfaces (KHR_materials_transmission with KHR_materials_ior):
// exact dielectric Fresnel, transmission tinted by baseColor, and the adjoint rule of Veach's
// thesis §5.2: in Radiance mode a refracted value carries 1/η_rel² (η_rel = η_t/η_i along the
// path), in Importance mode it does not.
//
// Both work in a canonical frame with wo above the surface: wo.z < 0 (arriving from inside) is
// mirrored to z > 0 together with wi, and the relative IOR becomes 1/η. `eta` below is always
// η_rel = η(wi's side when transmitted) / η(wo's side).
#include "material/bsdf_kinds.h"
#include "material/fresnel.h"
#include "material/microfacet.h"

namespace quartet::bsdf_detail {
namespace {

struct Canonical {
  vec3 wo;
  float eta;
  bool flipped;
  vec3 toCanonical(vec3 w) const { return flipped ? vec3(w.x, w.y, -w.z) : w; }
};

Canonical canonical(vec3 wo, float ior) {
  bool inside = wo.z < 0.f;
  return {inside ? vec3(wo.x, wo.y, -wo.z) : wo, inside ? 1.f / ior : ior, inside};
}

// Refraction scale of the transmitted value: 1/η_rel² for radiance, 1 for importance.
float transportScale(float eta, TransportMode mode) {
  return mode == TransportMode::Radiance ? 1.f / (eta * eta) : 1.f;
}

// ior 0 (meaningful only to the glTF dielectric BRDF) would make η_rel 0 or ∞ here.
float smoothIor(float eta) {
  return glm::max(eta, 1e-2f);
}

// A smooth interface with η = 1 transmits without bending; a rough one would put every
// microfacet normal on the same refracted direction (a delta inside a glossy lobe), so its η is
// kept this far from 1.
constexpr float kMinIorGap = 1e-3f;
float roughIor(float eta) {
  eta = smoothIor(eta);
  if (std::fabs(eta - 1.f) < kMinIorGap) return eta < 1.f ? 1.f - kMinIorGap : 1.f + kMinIorGap;
  return eta;
}

// Walter et al. 2007 in the canonical frame (wo.z > 0). Reflection, Eq. 20:
//   f = F D G2 / (4 μo μi), pdf = F · D_wo(h)/(4 wo·h).
// Transmission, Eq. 21 with i = wo (light flows wo → wi, i.e. the Importance-mode BSDF):
//   f = |wo·h||wi·h| / (μo |μi|) · η² (1 − F) D G2 / (wo·h + η wi·h)²,
//   pdf = (1 − F) · D_wo(h) · η² |wi·h| / (wo·h + η wi·h)²     (Eq. 17 Jacobian),
// with h = ±(wo + η wi)/|wo + η wi| in the upper hemisphere, wo·h > 0 > wi·h.
BsdfValue roughEvalCanonical(const BsdfParams& p, vec3 wo, vec3 wi, float eta, TransportMode mode) {
  if (wo.z < kMinCosTheta || std::fabs(wi.z) < kMinCosTheta) return {};
  float alpha = p.alpha;
  if (wi.z > 0.f) {
    vec3 h = glm::normalize(wo + wi);
    float cosOH = glm::dot(wo, h);
    float fr = fresnelDielectric(cosOH, eta);
    float d = ggxD(h, alpha);
    float f = fr * d * ggxG2(wo, wi, alpha) / (4.f * wo.z * wi.z);
    return {vec3(f), fr * ggxG1(wo, alpha) * d / (4.f * wo.z)};
  }
  vec3 hRaw = wo + eta * wi;
  float lenSq = glm::dot(hRaw, hRaw);
  if (!(lenSq > 1e-12f)) return {};
  vec3 h = hRaw / std::sqrt(lenSq);
  if (h.z < 0.f) h = -h;
  float cosOH = glm::dot(wo, h), cosIH = glm::dot(wi, h);
  if (cosOH <= 0.f || cosIH >= 0.f) return {};  // back-facing microfacet for one of the two
  float ft = 1.f - fresnelDielectric(cosOH, eta);
  float d = ggxD(h, alpha);
  // (wo·h + η wi·h)² = |wo + η wi|² since h ∥ wo + η wi.
  float jacobian = eta * eta * -cosIH / lenSq;
  float f = cosOH * d * ggxG2(wo, wi, alpha) * ft * jacobian / (wo.z * -wi.z);
  float pdf = ft * ggxVisibleNormalPdf(wo, h, alpha) * jacobian;
  return {p.baseColor * (f * transportScale(eta, mode)), pdf};
}

}  // namespace

bool smoothDielectricSample(const BsdfParams& p, vec3 wo, float uLobe, TransportMode mode,
                            BsdfSample* out) {
  Canonical c = canonical(wo, smoothIor(p.eta));
  float fr = fresnelDielectric(c.wo.z, c.eta);
  vec3 wi;
  if (uLobe < fr) {
    wi = vec3(-c.wo.x, -c.wo.y, c.wo.z);
    *out = {c.toCanonical(wi), vec3(fr), fr, kLobeReflection | kLobeSpecular, 1.f};
    return true;
  }
  if (!refractDirection(c.wo, vec3(0.f, 0.f, 1.f), c.eta, &wi)) return false;
  float ft = 1.f - fr;
  *out = {c.toCanonical(wi), p.baseColor * (ft * transportScale(c.eta, mode)), ft,
          kLobeTransmission | kLobeSpecular, c.eta};
  return true;
}

BsdfValue roughDielectricEval(const BsdfParams& p, vec3 wo, vec3 wi, TransportMode mode) {
  Canonical c = canonical(wo, roughIor(p.eta));
  return roughEvalCanonical(p, c.wo, c.toCanonical(wi), c.eta, mode);
}

// Visible normal from wo, then reflection with probability F(wo·h), else refraction through h.
bool roughDielectricSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, TransportMode mode,
                           BsdfSample* out) {
  Canonical c = canonical(wo, roughIor(p.eta));
  if (c.wo.z < kMinCosTheta) return false;
  vec3 h = sampleGgxVisibleNormal(c.wo, p.alpha, u);
  float cosOH = glm::dot(c.wo, h);
  if (cosOH <= 0.f) return false;
  bool reflect = uLobe < fresnelDielectric(cosOH, c.eta);
  vec3 wi;
  if (reflect) {
    wi = reflectAbout(c.wo, h);
    if (wi.z < kMinCosTheta) return false;
  } else {
    if (!refractDirection(c.wo, h, c.eta, &wi) || wi.z > -kMinCosTheta) return false;
  }
  BsdfValue v = roughEvalCanonical(p, c.wo, wi, c.eta, mode);
  if (v.pdf <= 0.f) return false;
  uint8_t lobe = kLobeGlossy | (reflect ? kLobeReflection : kLobeTransmission);
  *out = {c.toCanonical(wi), v.f, v.pdf, lobe, reflect ? 1.f : c.eta};
  return true;
}

}  // namespace quartet::bsdf_detail
