#include "scene/camera_select.h"

#include <charconv>

#include "scene/scene_error.h"

namespace quartet {

Camera selectCamera(const Scene& scene, const std::string& spec,
                    std::vector<std::string>* warnings) {
  if (scene.cameras.empty()) {
    if (!spec.empty())
      throw SceneError(scene.path, "camera '" + spec + "' requested, but the scene has no cameras");
    if (warnings)
      warnings->push_back(
          "scene has no camera; using a default camera that frames the scene bounds");
    return frameBounds(scene.bounds);
  }
  if (spec.empty()) return scene.cameras.front();
  size_t index = 0;
  auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), index);
  if (ec == std::errc() && end == spec.data() + spec.size()) {
    if (index >= scene.cameras.size())
      throw SceneError(scene.path, "camera index " + spec + " out of range (the scene has " +
                                       std::to_string(scene.cameras.size()) + ")");
    return scene.cameras[index];
  }
  for (const Camera& c : scene.cameras)
    if (c.name == spec) return c;
  throw SceneError(scene.path, "no camera named '" + spec + "'");
}

}  // namespace quartet
