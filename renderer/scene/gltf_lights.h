#pragma once
// Emitters: emissive triangles (one-sided area lights) and KHR_lights_punctual lights, plus the
// power distribution that chooses among them.
#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/gltf_context.h"

namespace quartet::gltf {

// A node that carries a KHR_lights_punctual light, with its world matrix.
struct PunctualLightNode {
  int node;
  int light;
  glm::dmat4 world;
};

// One Light per triangle whose material emits; fills Scene::triLight. Needs the final geometry.
void addAreaLights(Context& ctx);
// Needs Scene::bounds (a directional light's power is over the scene's bounding disc).
void addPunctualLights(Context& ctx, const std::vector<PunctualLightNode>& nodes);
// The environment (scene/environment.h) as one more emitter; needs Scene::bounds. Throws
// SceneError naming the map's file when it cannot be read.
void addEnvironmentLight(Scene& scene, const EnvironmentSettings& settings);
// Scene::lightPower over Light::power.
void buildLightDistribution(Scene& scene);

}  // namespace quartet::gltf
