// The switch over MaterialKind behind bsdf.h; the lobes themselves are in bsdf_reflection.cpp
// and bsdf_dielectric.cpp.
#include "material/bsdf.h"

#include "material/bsdf_kinds.h"

namespace quartet {

using namespace bsdf_detail;

namespace bsdf_detail {

BsdfParams sanitized(const BsdfParams& p) {
  BsdfParams s = p;
  s.baseColor = glm::max(p.baseColor, vec3(0.f));
  s.specularColor = glm::max(p.specularColor, vec3(0.f));
  s.metallic = glm::clamp(p.metallic, 0.f, 1.f);
  s.specularFactor = glm::clamp(p.specularFactor, 0.f, 1.f);
  s.alpha = glm::clamp(p.alpha, kDeltaAlpha, 1.f);  // NaN-free GGX, and the albedo table's range
  // ior 0 and ∞ mean F0 = 1 to KHR_materials_specular's spec-gloss conversion; 1e4 keeps that
  // (F0 = 0.9996) without ∞/∞ in the Fresnel terms.
  s.eta = std::isnan(p.eta) ? 1.5f : glm::clamp(p.eta, 0.f, 1e4f);
  return s;
}

}  // namespace bsdf_detail

namespace {

// Reflection kinds are two-sided: mirror both directions so wo is above (bsdf_kinds.h).
vec3 upper(vec3 w, bool flip) {
  return flip ? vec3(w.x, w.y, -w.z) : w;
}

BsdfValue evalPdf(const BsdfParams& raw, vec3 wo, vec3 wi, TransportMode mode) {
  BsdfParams p = sanitized(raw);
  bool flip = wo.z < 0.f;
  switch (p.kind) {
    case MaterialKind::Diffuse:
      return diffuseEval(p, upper(wo, flip), upper(wi, flip));
    case MaterialKind::Plastic:
      return plasticEval(p, upper(wo, flip), upper(wi, flip));
    case MaterialKind::Conductor:
      return conductorEval(p, upper(wo, flip), upper(wi, flip));
    case MaterialKind::MetalMix:
      return metalMixEval(p, upper(wo, flip), upper(wi, flip));
    case MaterialKind::RoughDielectric:
      return roughDielectricEval(p, wo, wi, mode);
    case MaterialKind::Mirror:
    case MaterialKind::SmoothDielectric:
      return {};
  }
  return {};
}

}  // namespace

uint8_t bsdfLobes(const BsdfParams& p) {
  switch (p.kind) {
    case MaterialKind::Diffuse:
      return kLobeReflection | kLobeDiffuse;
    case MaterialKind::Plastic:
    case MaterialKind::MetalMix:
      return kLobeReflection | kLobeDiffuse | kLobeGlossy;
    case MaterialKind::Conductor:
      return kLobeReflection | kLobeGlossy;
    case MaterialKind::Mirror:
      return kLobeReflection | kLobeSpecular;
    case MaterialKind::SmoothDielectric:
      return kLobeReflection | kLobeTransmission | kLobeSpecular;
    case MaterialKind::RoughDielectric:
      return kLobeReflection | kLobeTransmission | kLobeGlossy;
  }
  return 0;
}

vec3 bsdfEval(const BsdfParams& p, vec3 wo, vec3 wi, TransportMode mode) {
  return evalPdf(p, wo, wi, mode).f;
}

float bsdfPdf(const BsdfParams& p, vec3 wo, vec3 wi) {
  // The density does not depend on the transport mode.
  return evalPdf(p, wo, wi, TransportMode::Radiance).pdf;
}

bool bsdfSample(const BsdfParams& raw, vec3 wo, float uLobe, vec2 u, TransportMode mode,
                BsdfSample* out) {
  BsdfParams p = sanitized(raw);
  bool flip = wo.z < 0.f;
  bool ok = false;
  switch (p.kind) {
    case MaterialKind::Diffuse:
      ok = diffuseSample(p, upper(wo, flip), u, out);
      break;
    case MaterialKind::Plastic:
      ok = plasticSample(p, upper(wo, flip), uLobe, u, out);
      break;
    case MaterialKind::Conductor:
      ok = conductorSample(p, upper(wo, flip), u, out);
      break;
    case MaterialKind::MetalMix:
      ok = metalMixSample(p, upper(wo, flip), uLobe, u, out);
      break;
    case MaterialKind::Mirror:
      ok = mirrorSample(p, upper(wo, flip), out);
      break;
    case MaterialKind::SmoothDielectric:
      return smoothDielectricSample(p, wo, uLobe, mode, out);
    case MaterialKind::RoughDielectric:
      return roughDielectricSample(p, wo, uLobe, u, mode, out);
  }
  if (ok) out->wi = upper(out->wi, flip);
  return ok;
}

}  // namespace quartet
