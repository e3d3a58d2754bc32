#pragma once
// Emitters: one entry per emissive triangle plus KHR_lights_punctual lights. Units follow glTF:
// area lights carry radiance (emissiveFactor × strength, W·sr⁻¹·m⁻², with the emissive
// texture multiplying it per point); point and spot lights intensity (W·sr⁻¹), directional
// lights irradiance (W·m⁻²) — all RGB, with glTF's candela/lux read as such.
#include <cstdint>

#include "math/vec.h"

namespace quartet {

enum class LightKind : uint8_t { Area, Point, Spot, Directional };

struct Light {
  LightKind kind = LightKind::Area;
  vec3 position{0.f};        // point, spot
  vec3 direction{0.f, 0.f, -1.f};  // spot, directional: the direction light travels
  vec3 intensity{0.f};       // point, spot: W/sr; directional: W/m²; area: radiance Le
  float cosInner = 1.f;      // spot: full intensity inside, smooth fall-off to cosOuter
  float cosOuter = 0.f;
  uint32_t triangle = 0;     // area: index into Scene::triangles
  float area = 0.f;          // area: triangle area
  float power = 0.f;         // total emitted flux, W (luminance), drives the choice of emitter
};

}  // namespace quartet
