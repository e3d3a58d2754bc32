#include "material/bsdf_world.h"

namespace quartet {
namespace {

// Cosines of wo and wi with both normals.
struct HitCosines {
  float oNg, oNs, iNg, iNs;
};

HitCosines hitCosines(vec3 ng, vec3 ns, vec3 woW, vec3 wiW) {
  return {glm::dot(woW, ng), glm::dot(woW, ns), glm::dot(wiW, ng), glm::dot(wiW, ns)};
}
HitCosines hitCosines(const SurfaceHit& hit, vec3 woW, vec3 wiW) {
  return hitCosines(hit.ng, hit.shading.n, woW, wiW);
}

// The leak rule of bsdf_world.h: wo on the same side of both normals, and wi reflected (or
// transmitted) by the geometric normal exactly when it is by the shading normal.
bool sidesAgree(const HitCosines& c) {
  if (!(c.oNg * c.oNs > 0.f) || c.iNg == 0.f) return false;
  return (c.oNs * c.iNs > 0.f) == (c.oNg * c.iNg > 0.f);
}

// f |wi·ns| in Radiance mode, f |wi·ns| × |wo·ns||wi·ng| / (|wo·ng||wi·ns|) in Importance mode
// (Veach 1997 Eq. 5.19), written without dividing by |wi·ns|.
vec3 projected(vec3 f, const HitCosines& c, TransportMode mode) {
  if (mode == TransportMode::Radiance) return f * std::fabs(c.iNs);
  return f * (std::fabs(c.oNs) * std::fabs(c.iNg) / std::fabs(c.oNg));
}

}  // namespace

BsdfParams resolveBsdf(const Material& m, const std::vector<Texture>& textures, vec2 uv0, vec2 uv1,
                       vec3 vertexColor) {
  auto lookup = [&](const TextureSlot& slot) {
    return static_cast<size_t>(slot.texture) < textures.size()
               ? textures[slot.texture].lookup(slot.uv(uv0, uv1))
               : vec3(1.f);
  };
  BsdfParams p;
  p.kind = m.kind;
  // glTF: base colour = factor × texture × COLOR_0.
  vec3 base = m.baseColor * vertexColor;
  if (m.baseColorTexture.present()) base *= lookup(m.baseColorTexture);
  p.baseColor = glm::clamp(base, 0.f, 1.f);
  float metallic = m.metallic, roughness = m.roughness;
  if (m.metallicRoughnessTexture.present()) {
    const vec3 mr = lookup(m.metallicRoughnessTexture);
    roughness *= mr.y;  // glTF: roughness in G, metalness in B
    metallic *= mr.z;
  }
  p.metallic = glm::clamp(metallic, 0.f, 1.f);
  roughness = glm::clamp(roughness, 0.f, 1.f);
  p.alpha = roughness * roughness;
  switch (m.kind) {
    case MaterialKind::Plastic:
    case MaterialKind::Conductor:
    case MaterialKind::MetalMix:
    case MaterialKind::RoughDielectric:
      p.alpha = glm::max(p.alpha, kDeltaAlpha);
      break;
    case MaterialKind::Diffuse:
    case MaterialKind::Mirror:
    case MaterialKind::SmoothDielectric:
      break;
  }
  p.eta = m.ior;
  p.specularFactor = glm::clamp(m.specularFactor, 0.f, 1.f);
  p.specularColor = glm::max(m.specularColor, vec3(0.f));
  return p;
}

vec3 bsdfEvalWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, vec3 wiW,
                   TransportMode mode) {
  return bsdfEvalWorld(p, hit.ng, hit.shading, woW, wiW, mode);
}

vec3 bsdfEvalWorld(const BsdfParams& p, vec3 ng, const Frame& fr, vec3 woW, vec3 wiW,
                   TransportMode mode) {
  HitCosines c = hitCosines(ng, fr.n, woW, wiW);
  if (!sidesAgree(c)) return vec3(0.f);
  return projected(bsdfEval(p, fr.toLocal(woW), fr.toLocal(wiW), mode), c, mode);
}

float bsdfPdfWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, vec3 wiW) {
  if (!sidesAgree(hitCosines(hit, woW, wiW))) return 0.f;
  return bsdfPdf(p, hit.shading.toLocal(woW), hit.shading.toLocal(wiW));
}

bool bsdfSampleWorld(const BsdfParams& p, const SurfaceHit& hit, vec3 woW, float uLobe, vec2 u,
                     TransportMode mode, BsdfWorldSample* out) {
  const Frame& fr = hit.shading;
  float oNg = glm::dot(woW, hit.ng), oNs = glm::dot(woW, fr.n);
  if (!(oNg * oNs > 0.f)) return false;
  BsdfSample s;
  if (!bsdfSample(p, fr.toLocal(woW), uLobe, u, mode, &s)) return false;
  vec3 wiW = glm::normalize(fr.toWorld(s.wi));
  HitCosines c = hitCosines(hit, woW, wiW);
  if (!sidesAgree(c)) return false;
  vec3 weight;
  if (s.isDelta()) {
    // The delta lobe's f/pdf already stands for f |wi·ns| / pdf: only Eq. 5.19 is left to apply.
    weight = s.f / s.pdf;
    if (mode == TransportMode::Importance) {
      if (c.iNs == 0.f) return false;
      weight *= std::fabs(c.oNs) * std::fabs(c.iNg) / (std::fabs(c.oNg) * std::fabs(c.iNs));
    }
  } else {
    weight = projected(s.f, c, mode) / s.pdf;
  }
  *out = {wiW, weight, s.pdf, s.lobe, s.etaRel};
  return true;
}

}  // namespace quartet
