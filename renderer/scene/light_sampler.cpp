#include "scene/light_sampler.h"

#include "math/ray_offset.h"
#include "sampling/warp.h"
#include "scene/placed_triangle.h"

namespace quartet {
namespace {

struct TrianglePoint {
  vec3 p, n;
  vec2 uv0, uv1;
  float errorMagnitude;
  uint32_t material;
  // The light's area as its density sees it: the triangle's own area for a baked emitter, for
  // an instance's the drawn area of the chosen triangle over its probability, so that the area
  // density is 1/area either way.
  float area;
};

TrianglePoint pointOnTriangle(const Scene& scene, uint32_t instance, uint32_t t, vec2 u) {
  const PlacedTriangle pt = placedTriangle(scene, instance, t);
  const uvec3 tri = pt.index;
  vec2 b = sampleUniformTriangle(u);
  float b2 = 1.f - b.x - b.y;
  const vec3 p0 = pt.p[0], p1 = pt.p[1], p2 = pt.p[2];
  TrianglePoint tp;
  // Barycentrics (b.x, b.y, b2) weight vertices 0, 1, 2.
  tp.p = b.x * p0 + b.y * p1 + b2 * p2;
  tp.errorMagnitude =
      errorMagnitude(b.x, b.y, b2, pt.magnitude[0], pt.magnitude[1], pt.magnitude[2]);
  tp.n = glm::normalize(frontFaceCross(pt));
  tp.uv0 = b.x * scene.uv0[tri.x] + b.y * scene.uv0[tri.y] + b2 * scene.uv0[tri.z];
  tp.uv1 = b.x * scene.uv1[tri.x] + b.y * scene.uv1[tri.y] + b2 * scene.uv1[tri.z];
  tp.material = scene.triMaterial[t];
  return tp;
}

float drawnArea(const Scene& scene, uint32_t instance, uint32_t t) {
  const PlacedTriangle pt = placedTriangle(scene, instance, t);
  return 0.5f * glm::length(glm::cross(pt.p[1] - pt.p[0], pt.p[2] - pt.p[0]));
}

// A point on area light l: its triangle, or for an instance one of its prototype's emissive
// triangles drawn by uChoice ∝ MeshPrototype::emitterPower, then uniform on it.
bool pointOnAreaLight(const Scene& scene, const Light& l, float uChoice, vec2 u,
                      TrianglePoint* out) {
  if (l.instance == kNoInstance) {
    *out = pointOnTriangle(scene, kNoInstance, l.triangle, u);
    out->area = l.area;
    return true;
  }
  const MeshPrototype& mesh = scene.meshes[scene.instances[l.instance].mesh];
  float pmf = 0.f;
  const uint32_t t = mesh.emitters[mesh.emitterPower.sample(uChoice, &pmf)];
  *out = pointOnTriangle(scene, l.instance, t, u);
  out->area = drawnArea(scene, l.instance, t) / pmf;
  return pmf > 0.f && out->area > 0.f && std::isfinite(out->area);
}

// Radiance of area light l at a point of `material`: the light's own radiance for a baked
// triangle, the material's for an instance (whose prototype may hold several emissive materials).
vec3 emittedRadiance(const Scene& scene, const Light& l, uint32_t material, vec2 uv0, vec2 uv1) {
  const Material& m = scene.materials[material];
  vec3 le = l.instance == kNoInstance ? l.intensity : m.emission;
  if (m.emissiveTexture.present())
    le *= scene.textures[m.emissiveTexture.texture].lookup(m.emissiveTexture.uv(uv0, uv1));
  return le;
}

float sceneRadius(const Scene& scene) {
  return 0.5f * glm::length(scene.bounds.diagonal());
}

}  // namespace

float spotFalloff(const Light& l, vec3 w) {
  float c = glm::dot(w, l.direction);
  if (c >= l.cosInner) return 1.f;
  if (c <= l.cosOuter) return 0.f;
  float t = (c - l.cosOuter) / glm::max(l.cosInner - l.cosOuter, 1e-6f);
  return t * t;
}

bool sampleLightLi(const Scene& scene, vec3 ref, float uLight, vec2 u, LightLiSample* out) {
  if (scene.lights.empty()) return false;
  float pmf, uChoice;
  const size_t index = scene.lightPower.sample(uLight, &pmf, &uChoice);
  if (pmf <= 0.f) return false;
  const Light& l = scene.lights[index];
  switch (l.kind) {
    case LightKind::Area: {
      TrianglePoint tp;
      if (!pointOnAreaLight(scene, l, uChoice, u, &tp)) return false;
      vec3 d = tp.p - ref;
      float dist2 = glm::dot(d, d);
      if (!(dist2 > 0.f)) return false;
      vec3 wi = d / std::sqrt(dist2);
      float cosLight = -glm::dot(tp.n, wi);
      if (cosLight <= 0.f) return false;  // one-sided emitters: the back face is dark
      out->wi = wi;
      out->pLight = tp.p;
      out->Li = emittedRadiance(scene, l, tp.material, tp.uv0, tp.uv1);
      out->pdf = pmf * dist2 / (cosLight * tp.area);
      out->delta = false;
      return std::isfinite(out->pdf);
    }
    case LightKind::Point:
    case LightKind::Spot: {
      vec3 d = l.position - ref;
      float dist2 = glm::dot(d, d);
      if (!(dist2 > 0.f)) return false;
      out->wi = d / std::sqrt(dist2);
      out->pLight = l.position;
      float falloff = l.kind == LightKind::Spot ? spotFalloff(l, -out->wi) : 1.f;
      out->Li = l.intensity * (falloff / dist2);
      out->pdf = pmf;
      out->delta = true;
      return falloff > 0.f;
    }
    case LightKind::Directional: {
      out->wi = -l.direction;
      out->pLight =
          ref + out->wi * (4.f * sceneRadius(scene) + glm::length(ref - scene.bounds.center()));
      out->Li = l.intensity;
      out->pdf = pmf;
      out->delta = true;
      return true;
    }
    case LightKind::Environment: {
      float pdfDir = 0.f;
      out->wi = scene.environment->sample(u, &pdfDir);
      if (!(pdfDir > 0.f)) return false;
      // A point beyond the scene along wi: the shadow ray then tests the whole way out.
      out->pLight =
          ref + out->wi * (4.f * sceneRadius(scene) + glm::length(ref - scene.bounds.center()));
      out->Li = scene.environment->radiance(out->wi);
      out->pdf = pmf * pdfDir;
      out->delta = false;
      return std::isfinite(out->pdf);
    }
  }
  return false;
}

vec3 environmentLe(const Scene& scene, vec3 w) {
  return scene.environment ? scene.environment->radiance(w) : vec3(0.f);
}

float environmentLiPdf(const Scene& scene, vec3 w) {
  if (!scene.environment) return 0.f;
  return scene.lightPower.pmf(static_cast<size_t>(scene.environmentLight)) *
         scene.environment->pdf(w);
}

float areaLightLiPdf(const Scene& scene, const SurfaceHit& lightHit, vec3 ref) {
  const Light& l = scene.lights[lightHit.light];
  float area = l.area;
  if (l.instance != kNoInstance) {
    const MeshPrototype& mesh = scene.meshes[scene.instances[l.instance].mesh];
    area = drawnArea(scene, l.instance, lightHit.triangle) /
           mesh.emitterPower.pmf(static_cast<size_t>(scene.triLight[lightHit.triangle]));
  }
  vec3 d = lightHit.p - ref;
  float dist2 = glm::dot(d, d);
  float cosLight = std::fabs(glm::dot(lightHit.ng, d)) / std::sqrt(dist2);
  if (!(cosLight > 0.f) || !(area > 0.f) || !std::isfinite(area)) return 0.f;
  return scene.lightPower.pmf(lightHit.light) * dist2 / (cosLight * area);
}

vec3 areaLightLe(const Scene& scene, const SurfaceHit& hit, vec3 w) {
  if (hit.light < 0 || glm::dot(hit.ng, w) <= 0.f) return vec3(0.f);
  return emittedRadiance(scene, scene.lights[hit.light], hit.material, hit.uv0, hit.uv1);
}

bool sampleLightLe(const Scene& scene, float uLight, vec2 uPos, vec2 uDir, LightLeSample* out) {
  if (scene.lights.empty()) return false;
  float pmf, uChoice;
  const size_t index = scene.lightPower.sample(uLight, &pmf, &uChoice);
  if (pmf <= 0.f) return false;
  const Light& l = scene.lights[index];
  out->pmf = pmf;
  out->light = static_cast<int>(index);
  switch (l.kind) {
    case LightKind::Area: {
      TrianglePoint tp;
      if (!pointOnAreaLight(scene, l, uChoice, uPos, &tp)) return false;
      vec3 local = sampleCosineHemisphere(uDir);
      if (local.z <= 0.f) return false;
      out->p = tp.p;
      out->n = tp.n;
      out->pErrorMagnitude = tp.errorMagnitude;
      out->dir = Frame::fromNormal(tp.n).toWorld(local);
      out->pdfPos = 1.f / tp.area;
      out->pdfDir = cosineHemispherePdf(local.z);
      // Le·cos / (pmf · (1/A) · cos/π) = Le·π·A / pmf.
      out->beta = emittedRadiance(scene, l, tp.material, tp.uv0, tp.uv1) * (kPi * tp.area / pmf);
      return true;
    }
    case LightKind::Point: {
      out->p = l.position;
      out->n = vec3(0.f);
      out->dir = sampleUniformSphere(uDir);
      out->pdfPos = 1.f;
      out->pdfDir = uniformSpherePdf();
      out->beta = l.intensity * (4.f * kPi / pmf);
      return true;
    }
    case LightKind::Spot: {
      vec3 local = sampleUniformCone(uDir, l.cosOuter);
      out->p = l.position;
      out->n = vec3(0.f);
      out->dir = Frame::fromNormal(l.direction).toWorld(local);
      out->pdfPos = 1.f;
      out->pdfDir = uniformConePdf(l.cosOuter);
      out->beta = l.intensity * (spotFalloff(l, out->dir) / (pmf * out->pdfDir));
      return out->pdfDir > 0.f && std::isfinite(out->pdfDir);
    }
    case LightKind::Directional: {
      // A disc of the scene's bounding radius, perpendicular to the light, upstream of the scene.
      float radius = sceneRadius(scene);
      Frame f = Frame::fromNormal(l.direction);
      vec2 d = sampleConcentricDisk(uPos) * radius;
      out->p = scene.bounds.center() - l.direction * radius + f.s * d.x + f.t * d.y;
      out->n = l.direction;
      out->dir = l.direction;
      out->pdfPos = 1.f / (kPi * radius * radius);
      out->pdfDir = 1.f;
      out->beta = l.intensity * (kPi * radius * radius / pmf);
      return radius > 0.f;
    }
    case LightKind::Environment: {
      // As a directional light from every direction: ω_sky drawn from the map's density, the
      // photon leaves a disc of the bounding radius R perpendicular to it, upstream of the scene,
      // travelling along −ω_sky; β = L(ω) / (pmf · p(ω) · 1/(πR²)) (Pharr et al. §16.1.5).
      const float radius = sceneRadius(scene);
      float pdfDir = 0.f;
      const vec3 sky = scene.environment->sample(uDir, &pdfDir);
      if (!(pdfDir > 0.f) || !(radius > 0.f)) return false;
      const Frame f = Frame::fromNormal(sky);
      const vec2 d = sampleConcentricDisk(uPos) * radius;
      out->dir = -sky;
      out->p = scene.bounds.center() + sky * radius + f.s * d.x + f.t * d.y;
      out->n = out->dir;
      out->pdfPos = 1.f / (kPi * radius * radius);
      out->pdfDir = pdfDir;
      out->beta = scene.environment->radiance(sky) * (kPi * radius * radius / (pmf * pdfDir));
      return isFinite(out->beta);
    }
  }
  return false;
}

}  // namespace quartet
