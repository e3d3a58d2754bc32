#pragma once
// State shared by the parts of the glTF loader (internal to renderer/scene/gltf_*.cpp): the
// parsed tinygltf model, the Scene being filled, and the one way to fail or warn. Only the
// loader's .cpp files include this, so tinygltf stays out of every public header.
#include <tiny_gltf.h>

#include <map>
#include <set>
#include <string>

#include "scene/scene.h"
#include "scene/scene_error.h"

namespace quartet::gltf {

struct Context {
  Context(const std::string& p, const tinygltf::Model& m, Scene& s) : path(p), model(m), scene(s) {}
  const std::string& path;
  const tinygltf::Model& model;
  Scene& scene;
  std::set<std::string> warnedOnce;
  int defaultMaterial = -1;           // Scene::materials index, once a primitive needs it
  std::map<int, int> textureOfImage;  // 2 × glTF image + (sRGB ? 1 : 0) → Scene::textures index

  [[noreturn]] void fail(const std::string& problem) const { throw SceneError(path, problem); }
  void warn(const std::string& line) { scene.warnings.push_back(line); }
  // For findings that would repeat per material or per node: report the first only.
  void warnOnce(const std::string& line) {
    if (warnedOnce.insert(line).second) warn(line);
  }
  void recordIgnoredExtension(const std::string& name) {
    auto& ignored = scene.effects.ignoredExtensions;
    for (const auto& e : ignored)
      if (e == name) return;
    ignored.push_back(name);
    warn("extension " + name + " is not supported and was ignored");
  }
};

// "mesh 3 'Cube'" or "mesh 3" when unnamed: how messages refer to glTF objects.
inline std::string describeObject(const char* kind, int index, const std::string& name) {
  std::string s = std::string(kind) + " " + std::to_string(index);
  if (!name.empty()) s += " '" + name + "'";
  return s;
}

}  // namespace quartet::gltf
