#pragma once
// The environment's settings as the JSON outputs record them (quartet-render, viewer snapshots):
// null when there is none, so a reader can tell an unlit-by-sky render from an old file.
#include <nlohmann/json.hpp>

#include "scene/environment.h"

namespace quartet {

inline nlohmann::json environmentJson(const EnvironmentSettings& e) {
  if (!e.enabled()) return nullptr;
  nlohmann::json j = {{"strength", e.strength},
                      {"rotationDegrees", e.rotationDegrees},
                      {"mapping", "equirectangular, Blender's world orientation (+Y up)"}};
  if (!e.file.empty()) j["file"] = e.file.string();
  if (e.color && e.file.empty()) j["color"] = {e.color->r, e.color->g, e.color->b};
  return j;
}

}  // namespace quartet
