#include "scene/gltf_lights.h"

#include <algorithm>

#include "scene/placed_triangle.h"

namespace quartet::gltf {
namespace {

float triangleArea(const Scene& s, uint32_t instance, uint32_t t) {
  const PlacedTriangle pt = placedTriangle(s, instance, t);
  glm::dvec3 p0(pt.p[0]), p1(pt.p[1]), p2(pt.p[2]);
  return static_cast<float>(0.5 * glm::length(glm::cross(p1 - p0, p2 - p0)));
}

// The luminance of m's emission averaged over its emissive texture: a one-sided Lambertian
// emitter of area A sends Φ = π·A·L.
float averageLuminance(const Scene& s, const Material& m) {
  const vec3 average =
      m.emissiveTexture.present() ? s.textures[m.emissiveTexture.texture].average : vec3(1.f);
  return luminance(m.emission * average);
}

void warnOneSided(Context& ctx, const Material& m) {
  if (m.doubleSided)
    ctx.warnOnce("emission is one-sided (front face only), also for double-sided materials");
}

// Each prototype's emissive triangles get a slot in MeshPrototype::emitters and a pmf ∝ their
// object-space flux; each instance of an emissive prototype is one Light whose power is the flux
// as drawn. Under a non-uniform scale the pmf is not proportional to the drawn flux, which costs
// variance, not bias: the sampler's density divides by the drawn area (light_sampler.cpp).
void addInstanceLights(Context& ctx) {
  Scene& s = ctx.scene;
  for (MeshPrototype& mesh : s.meshes) {
    std::vector<float> weights;
    for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t) {
      const Material& m = s.materials[s.triMaterial[t]];
      if (!m.emissive()) continue;
      warnOneSided(ctx, m);
      s.triLight[t] = static_cast<int32_t>(mesh.emitters.size());
      mesh.emitters.push_back(t);
      weights.push_back(averageLuminance(s, m) * triangleArea(s, kNoInstance, t) * kPi);
    }
    if (!mesh.emitters.empty()) mesh.emitterPower = Distribution1D(weights);
  }
  for (size_t i = 0; i < s.instances.size(); ++i) {
    const MeshPrototype& mesh = s.meshes[s.instances[i].mesh];
    if (mesh.emitters.empty() || !(mesh.emitterPower.total() > 0.0)) continue;
    Light l;
    l.kind = LightKind::Area;
    l.instance = static_cast<uint32_t>(i);
    l.triangle = mesh.emitters.front();
    l.intensity = s.materials[s.triMaterial[l.triangle]].emission;
    double area = 0.0, power = 0.0;
    for (uint32_t t : mesh.emitters) {
      const double a = triangleArea(s, l.instance, t);
      area += a;
      power += a * averageLuminance(s, s.materials[s.triMaterial[t]]) * kPi;
    }
    l.area = static_cast<float>(area);
    l.power = static_cast<float>(power);
    if (!(l.power > 0.f)) continue;  // a singular transform: nothing is drawn to emit
    s.instances[i].light = static_cast<int32_t>(s.lights.size());
    s.lights.push_back(l);
  }
}

vec3 lightColor(const Context& ctx, const tinygltf::Light& l, const std::string& what) {
  if (l.color.empty()) return vec3(1.f);
  if (l.color.size() != 3) ctx.fail(what + ": color must have 3 components");
  return vec3(l.color[0], l.color[1], l.color[2]);
}

// Spot cone half-angles as KHR_lights_punctual constrains them: 0 ≤ inner < outer ≤ π/2.
void spotCone(Context& ctx, const tinygltf::SpotLight& spot, const std::string& what, Light* out) {
  double outer = spot.outerConeAngle, inner = spot.innerConeAngle;
  const double halfPi = 0.5 * 3.14159265358979323846;
  if (!std::isfinite(outer) || !std::isfinite(inner)) ctx.fail(what + ": cone angle is not finite");
  if (outer <= 0.0 || outer > halfPi || inner < 0.0 || inner > outer) {
    ctx.warn(what + ": cone angles outside 0 <= inner <= outer <= pi/2 were clamped");
    outer = std::clamp(outer, 1e-6, halfPi);
    inner = std::clamp(inner, 0.0, outer);
  }
  out->cosInner = static_cast<float>(std::cos(inner));
  out->cosOuter = static_cast<float>(std::cos(outer));
}

}  // namespace

void addAreaLights(Context& ctx) {
  Scene& s = ctx.scene;
  for (uint32_t t = 0; t < s.worldTriangleCount(); ++t) {
    const Material& m = s.materials[s.triMaterial[t]];
    if (!m.emissive()) continue;
    warnOneSided(ctx, m);
    Light l;
    l.kind = LightKind::Area;
    l.triangle = t;
    l.area = triangleArea(s, kNoInstance, t);
    l.intensity = m.emission;
    l.power = averageLuminance(s, m) * l.area * kPi;
    s.triLight[t] = static_cast<int32_t>(s.lights.size());
    s.lights.push_back(l);
  }
  addInstanceLights(ctx);
}

void addPunctualLights(Context& ctx, const std::vector<PunctualLightNode>& nodes) {
  Scene& s = ctx.scene;
  const float radius = s.bounds.empty() ? 0.f : 0.5f * glm::length(s.bounds.diagonal());
  for (const PunctualLightNode& n : nodes) {
    const tinygltf::Light& gl = ctx.model.lights[n.light];
    const std::string what =
        describeObject("light", n.light, gl.name) + " (node " + std::to_string(n.node) + ")";
    // KHR_lights_punctual intensities are candela (point, spot) and lux (directional): W/sr and
    // W/m² at kLumensPerWatt (scene/light.h), as Blender reads and writes them.
    Light l;
    l.intensity = lightColor(ctx, gl, what) * static_cast<float>(gl.intensity / kLumensPerWatt);
    if (!isFinite(l.intensity)) ctx.fail(what + ": intensity is not finite");
    if (l.intensity.x < 0.f || l.intensity.y < 0.f || l.intensity.z < 0.f) {
      ctx.warn(what + ": negative intensity clamped to 0");
      l.intensity = glm::max(l.intensity, vec3(0.f));
    }
    if (gl.range > 0.0)
      ctx.warnOnce("KHR_lights_punctual range is ignored (inverse-square fall-off kept)");
    l.position = vec3(n.world * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    // Lights shine down their local −z.
    glm::dvec3 dir = glm::dmat3(n.world) * glm::dvec3(0.0, 0.0, -1.0);
    const double len = glm::length(dir);
    if (!(len > 0.0) || !std::isfinite(len)) ctx.fail(what + ": the node's transform is singular");
    l.direction = vec3(dir / len);
    const float lum = luminance(l.intensity);
    if (gl.type == "point") {
      l.kind = LightKind::Point;
      l.power = 4.f * kPi * lum;
    } else if (gl.type == "spot") {
      l.kind = LightKind::Spot;
      spotCone(ctx, gl.spot, what, &l);
      // ∫ I(ω) dω with full intensity to the inner cone and, on average, half of it across the
      // fall-off band: 2π·I·(1 − ½(cosInner + cosOuter)).
      l.power = 2.f * kPi * lum * (1.f - 0.5f * (l.cosInner + l.cosOuter));
    } else if (gl.type == "directional") {
      l.kind = LightKind::Directional;
      // Irradiance E through the disc that covers the scene's bounding sphere: Φ = π·R²·E.
      l.power = kPi * radius * radius * lum;
    } else {
      ctx.fail(what + ": unknown light type '" + gl.type + "'");
    }
    s.lights.push_back(l);
  }
}

void addEnvironmentLight(Scene& scene, const EnvironmentSettings& settings) {
  auto map = std::make_shared<const EnvironmentMap>(settings);
  const float radius = 0.5f * glm::length(scene.bounds.diagonal());
  Light l;
  l.kind = LightKind::Environment;
  l.power = kPi * radius * radius * map->luminanceIntegral();
  scene.environment = std::move(map);
  scene.environmentLight = static_cast<int32_t>(scene.lights.size());
  scene.lights.push_back(l);
}

void buildLightDistribution(Scene& scene) {
  std::vector<float> power(scene.lights.size());
  for (size_t i = 0; i < power.size(); ++i) power[i] = scene.lights[i].power;
  scene.lightPower = Distribution1D(power);
}

}  // namespace quartet::gltf
