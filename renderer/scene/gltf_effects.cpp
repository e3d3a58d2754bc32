#include "scene/gltf_effects.h"

namespace quartet::gltf {
namespace {

void addMaterialEffects(const Material& m, Effects& fx) {
  switch (m.kind) {
    case MaterialKind::Diffuse:
      fx.add(Effect::Diffuse);
      break;
    case MaterialKind::Plastic:
      fx.add(Effect::Diffuse);
      // The coat is a GGX lobe unless KHR_materials_specular switched it off by colour.
      if (m.specularFactor > 0.f && !isBlack(m.specularColor)) fx.add(Effect::Glossy);
      break;
    case MaterialKind::Conductor:
      fx.add(Effect::Glossy);
      break;
    case MaterialKind::MetalMix:
      fx.add(Effect::Diffuse);
      fx.add(Effect::Glossy);
      break;
    case MaterialKind::Mirror:
      fx.add(Effect::DeltaReflection);
      break;
    case MaterialKind::SmoothDielectric:
      fx.add(Effect::DeltaReflection);
      fx.add(Effect::DeltaRefraction);
      break;
    case MaterialKind::RoughDielectric:
      fx.add(Effect::RoughRefraction);
      break;
  }
  const bool dielectric =
      m.kind == MaterialKind::SmoothDielectric || m.kind == MaterialKind::RoughDielectric;
  if (dielectric && m.absorbs()) fx.add(Effect::Absorption);
  if (m.baseColorTexture.present() || m.metallicRoughnessTexture.present())
    fx.add(Effect::Textures);
  if (m.normalTexture.present()) fx.add(Effect::NormalMaps);
  if (m.alphaMask) fx.add(Effect::AlphaMask);
}

}  // namespace

void collectEffects(Scene& scene) {
  Effects& fx = scene.effects;
  fx.mask = 0;
  std::vector<bool> used(scene.materials.size(), false);
  for (uint32_t m : scene.triMaterial) used[m] = true;
  for (size_t i = 0; i < used.size(); ++i)
    if (used[i]) addMaterialEffects(scene.materials[i], fx);
  if (!scene.colors.empty()) fx.add(Effect::VertexColors);
  for (const Light& l : scene.lights) {
    switch (l.kind) {
      case LightKind::Area:
        fx.add(Effect::AreaLights);
        if (scene.materials[scene.triMaterial[l.triangle]].emissiveTexture.present())
          fx.add(Effect::EmissiveTextures);
        if (l.instance != kNoInstance)
          for (uint32_t t : scene.meshes[scene.instances[l.instance].mesh].emitters)
            if (scene.materials[scene.triMaterial[t]].emissiveTexture.present())
              fx.add(Effect::EmissiveTextures);
        break;
      case LightKind::Point:
        fx.add(Effect::PointLights);
        break;
      case LightKind::Spot:
        fx.add(Effect::SpotLights);
        break;
      case LightKind::Directional:
        fx.add(Effect::DirectionalLights);
        break;
      case LightKind::Environment:
        fx.add(Effect::EnvironmentLight);
        break;
    }
  }
}

}  // namespace quartet::gltf
