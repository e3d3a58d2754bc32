// The opaque glTF BRDFs (glTF 2.0 Appendix B): Lambert, the dielectric specular layer over
// Lambert, the metal BRDF, their metallic mix, and the smooth-metal delta lobe. All take
// wo.z > 0 (bsdf_kinds.h).
#include "material/bsdf_kinds.h"
#include "material/fresnel.h"
#include "material/microfacet.h"
#include "material/specular_albedo.h"
#include "sampling/warp.h"

namespace quartet::bsdf_detail {
namespace {

// The GGX reflection terms shared by the glossy lobes for one (wo, wi) pair, both above the
// surface: the half vector, D·G2/(4 μo μi) (Walter 2007 Eq. 20 without F), and the
// visible-normal sampling density of wi, D_wo(h)/(4 wo·h) = G1(wo) D(h)/(4 μo) (Heitz 2018 §3).
struct GgxReflection {
  float cosOH = 0.f;
  float dg = 0.f;
  float pdf = 0.f;
};

GgxReflection ggxReflection(vec3 wo, vec3 wi, float alpha) {
  GgxReflection r;
  vec3 h = glm::normalize(wo + wi);
  float d = ggxD(h, alpha);
  r.cosOH = glm::dot(wo, h);
  r.dg = d * ggxG2(wo, wi, alpha) / (4.f * wo.z * wi.z);
  r.pdf = ggxG1(wo, alpha) * d / (4.f * wo.z);
  return r;
}

bool sampleGgxReflection(vec3 wo, float alpha, vec2 u, vec3* wi) {
  *wi = reflectAbout(wo, sampleGgxVisibleNormal(wo, alpha, u));
  return wi->z >= kMinCosTheta;
}

bool bothAbove(vec3 wo, vec3 wi) {
  return wo.z >= kMinCosTheta && wi.z >= kMinCosTheta;
}

// The dielectric layer's Fresnel per KHR_materials_specular: F0 = min(((η−1)/(η+1))² ·
// specularColor, 1) · specularFactor, F90 = specularFactor. η = 0 or ∞ (the extension's
// spec-gloss conversion) gives F0 = specularColor · specularFactor.
struct PlasticLayer {
  vec3 f0, f90;
};

PlasticLayer plasticLayer(const BsdfParams& p) {
  float r = std::isfinite(p.eta) ? (p.eta - 1.f) / (p.eta + 1.f) : 1.f;
  vec3 f0 = glm::min(vec3(r * r) * p.specularColor, vec3(1.f)) * p.specularFactor;
  return {f0, vec3(p.specularFactor)};
}

// Probability of sampling the specular layer: its share of the directional albedo at wo,
// E(μo) against ρ(1 − E(μo)) for the coupled diffuse term.
float plasticSpecularProbability(const BsdfParams& p, vec3 albedoO) {
  float spec = luminance(albedoO);
  float sum = spec + luminance(p.baseColor * (vec3(1.f) - albedoO));
  return sum > 0.f ? spec / sum : 0.f;
}

}  // namespace

BsdfValue diffuseEval(const BsdfParams& p, vec3 wo, vec3 wi) {
  if (!bothAbove(wo, wi)) return {};
  return {p.baseColor * kInvPi, cosineHemispherePdf(wi.z)};
}

bool diffuseSample(const BsdfParams& p, vec3 wo, vec2 u, BsdfSample* out) {
  vec3 wi = sampleCosineHemisphere(u);
  BsdfValue v = diffuseEval(p, wo, wi);
  if (v.pdf <= 0.f) return false;
  *out = {wi, v.f, v.pdf, kLobeReflection | kLobeDiffuse, 1.f};
  return true;
}

// f = F(wo·h) D G2/(4 μo μi) + ρ/π (1 − E(μo))(1 − E(μi))/(1 − Ē): the glTF dielectric BRDF's
// specular layer with the Kelemen–Szirmay-Kalos diffuse coupling of specular_albedo.h in place
// of glTF's fresnel_mix, which is neither reciprocal nor energy-conserving once integrated.
BsdfValue plasticEval(const BsdfParams& p, vec3 wo, vec3 wi) {
  if (!bothAbove(wo, wi)) return {};
  PlasticLayer layer = plasticLayer(p);
  vec3 albedoO = specularAlbedo(wo.z, p.alpha).withFresnel(layer.f0, layer.f90);
  vec3 albedoI = specularAlbedo(wi.z, p.alpha).withFresnel(layer.f0, layer.f90);
  vec3 average = specularAlbedoAverage(p.alpha).withFresnel(layer.f0, layer.f90);
  vec3 diffuseWeight = glm::clamp(vec3(1.f) - albedoO, 0.f, 1.f) *
                       glm::clamp(vec3(1.f) - albedoI, 0.f, 1.f) /
                       glm::max(vec3(1.f) - average, vec3(1e-6f));
  GgxReflection g = ggxReflection(wo, wi, p.alpha);
  float pSpec = plasticSpecularProbability(p, albedoO);
  vec3 f =
      fresnelSchlick(layer.f0, layer.f90, g.cosOH) * g.dg + p.baseColor * kInvPi * diffuseWeight;
  return {f, pSpec * g.pdf + (1.f - pSpec) * cosineHemispherePdf(wi.z)};
}

bool plasticSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, BsdfSample* out) {
  if (wo.z < kMinCosTheta) return false;
  PlasticLayer layer = plasticLayer(p);
  vec3 albedoO = specularAlbedo(wo.z, p.alpha).withFresnel(layer.f0, layer.f90);
  bool specular = uLobe < plasticSpecularProbability(p, albedoO);
  vec3 wi;
  if (specular) {
    if (!sampleGgxReflection(wo, p.alpha, u, &wi)) return false;
  } else {
    wi = sampleCosineHemisphere(u);
  }
  BsdfValue v = plasticEval(p, wo, wi);
  if (v.pdf <= 0.f) return false;
  uint8_t lobe = kLobeReflection | (specular ? kLobeGlossy : kLobeDiffuse);
  *out = {wi, v.f, v.pdf, lobe, 1.f};
  return true;
}

// glTF metal_brdf: Schlick Fresnel with F0 = baseColor on the GGX specular BRDF.
BsdfValue conductorEval(const BsdfParams& p, vec3 wo, vec3 wi) {
  if (!bothAbove(wo, wi)) return {};
  GgxReflection g = ggxReflection(wo, wi, p.alpha);
  return {fresnelSchlick(p.baseColor, g.cosOH) * g.dg, g.pdf};
}

bool conductorSample(const BsdfParams& p, vec3 wo, vec2 u, BsdfSample* out) {
  if (wo.z < kMinCosTheta) return false;
  vec3 wi;
  if (!sampleGgxReflection(wo, p.alpha, u, &wi)) return false;
  BsdfValue v = conductorEval(p, wo, wi);
  if (v.pdf <= 0.f) return false;
  *out = {wi, v.f, v.pdf, kLobeReflection | kLobeGlossy, 1.f};
  return true;
}

// glTF: mix(dielectric_brdf, metal_brdf, metallic); the pdf is the same mixture.
BsdfValue metalMixEval(const BsdfParams& p, vec3 wo, vec3 wi) {
  BsdfValue plastic = plasticEval(p, wo, wi);
  BsdfValue metal = conductorEval(p, wo, wi);
  float m = p.metallic;
  return {glm::mix(plastic.f, metal.f, m), glm::mix(plastic.pdf, metal.pdf, m)};
}

bool metalMixSample(const BsdfParams& p, vec3 wo, float uLobe, vec2 u, BsdfSample* out) {
  BsdfSample inner;
  bool metal = uLobe < p.metallic;
  if (metal) {
    if (!conductorSample(p, wo, u, &inner)) return false;
  } else {
    // Rescale the rest of [metallic, 1) to [0, 1) for the plastic's own lobe choice.
    float uPlastic = glm::min((uLobe - p.metallic) / (1.f - p.metallic), 0x1.fffffep-1f);
    if (!plasticSample(p, wo, uPlastic, u, &inner)) return false;
  }
  BsdfValue v = metalMixEval(p, wo, inner.wi);
  if (v.pdf <= 0.f) return false;
  *out = {inner.wi, v.f, v.pdf, inner.lobe, 1.f};
  return true;
}

// The α → 0 limit of the conductor: delta reflection about z with weight F_schlick(μo; F0 =
// baseColor). f is the weight itself and pdf 1 (bsdf.h's delta convention).
bool mirrorSample(const BsdfParams& p, vec3 wo, BsdfSample* out) {
  if (wo.z <= 0.f) return false;
  *out = {vec3(-wo.x, -wo.y, wo.z), fresnelSchlick(p.baseColor, wo.z), 1.f,
          kLobeReflection | kLobeSpecular, 1.f};
  return true;
}

}  // namespace quartet::bsdf_detail
