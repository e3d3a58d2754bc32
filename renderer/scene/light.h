#pragma once
// Emitters: one entry per emissive triangle plus KHR_lights_punctual lights, in radiometric
// units: area lights carry radiance (emissiveFactor × KHR_materials_emissive_strength, a plain
// multiplier, W·sr⁻¹·m⁻², with the emissive texture multiplying it per point); point and spot
// lights intensity (W·sr⁻¹), directional lights irradiance (W·m⁻²) — all RGB. glTF's punctual
// lights are photometric (candela, lux), converted at kLumensPerWatt as Blender's glTF importer
// and exporter do (its exporter writes a P-watt point light as P·683/(4π) cd and a sun of
// S W/m² as 683·S lux), so a Blender scene renders at Cycles' brightness.
#include <cstdint>

#include "material/surface_hit.h"
#include "math/vec.h"

namespace quartet {

// Luminous efficacy of the glTF and Blender conversion (the 555 nm peak, lm/W).
inline constexpr float kLumensPerWatt = 683.f;

// What the JSON outputs say of the units (one line, for people reading them).
inline constexpr const char* kLightUnitsNote =
    "KHR_lights_punctual intensity: candela (point, spot) and lux (directional) divided by 683 "
    "lm/W into W/sr and W/m2; emissive: emissiveFactor x KHR_materials_emissive_strength as "
    "radiance W/(m2 sr)";

// Environment: Scene::environment, infinitely far; its power is πR²∫L dω (R the scene's bounding
// radius: the flux through the disc its photons leave from, light_sampler.cpp).
enum class LightKind : uint8_t { Area, Point, Spot, Directional, Environment };

struct Light {
  LightKind kind = LightKind::Area;
  vec3 position{0.f};              // point, spot
  vec3 direction{0.f, 0.f, -1.f};  // spot, directional: the direction light travels
  vec3 intensity{0.f};             // point, spot: W/sr; directional: W/m²; area: radiance Le
  float cosInner = 1.f;            // spot: full intensity inside, smooth fall-off to cosOuter
  float cosOuter = 0.f;
  // Area: a baked triangle (Scene::triangles index) and its area; or, for an instance
  // (instance ≠ kNoInstance), every emissive triangle of its prototype as one emitter, chosen among
  // by MeshPrototype::emitterPower, triangle its first and area their total area as drawn.
  uint32_t triangle = 0;
  uint32_t instance = kNoInstance;
  float area = 0.f;
  float power = 0.f;  // total emitted flux, W (luminance), drives the choice of emitter
};

}  // namespace quartet
