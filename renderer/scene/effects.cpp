#include "scene/effects.h"

namespace quartet {
namespace {

constexpr Effect kAllEffects[] = {
    Effect::Diffuse,         Effect::Glossy,           Effect::DeltaReflection,
    Effect::DeltaRefraction, Effect::RoughRefraction,  Effect::Absorption,
    Effect::Textures,        Effect::EmissiveTextures, Effect::AreaLights,
    Effect::PointLights,     Effect::SpotLights,       Effect::DirectionalLights,
    Effect::VertexColors,    Effect::NormalMaps,       Effect::EnvironmentLight,
    Effect::AlphaMask,
};

}  // namespace

const char* effectName(Effect e) {
  switch (e) {
    case Effect::Diffuse:
      return "diffuse";
    case Effect::Glossy:
      return "glossy";
    case Effect::DeltaReflection:
      return "delta-reflection";
    case Effect::DeltaRefraction:
      return "delta-refraction";
    case Effect::RoughRefraction:
      return "rough-refraction";
    case Effect::Absorption:
      return "absorption";
    case Effect::Textures:
      return "textures";
    case Effect::EmissiveTextures:
      return "emissive-textures";
    case Effect::AreaLights:
      return "area-lights";
    case Effect::PointLights:
      return "point-lights";
    case Effect::SpotLights:
      return "spot-lights";
    case Effect::DirectionalLights:
      return "directional-lights";
    case Effect::VertexColors:
      return "vertex-colors";
    case Effect::NormalMaps:
      return "normal-maps";
    case Effect::EnvironmentLight:
      return "environment-light";
    case Effect::AlphaMask:
      return "alpha-mask";
  }
  return "unknown";
}

std::vector<std::string> Effects::names() const {
  std::vector<std::string> out;
  for (Effect e : kAllEffects)
    if (has(e)) out.emplace_back(effectName(e));
  return out;
}

std::string Effects::describe() const {
  std::string out;
  for (const std::string& name : names()) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out.empty() ? "none" : out;
}

}  // namespace quartet
