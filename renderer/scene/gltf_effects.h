#pragma once
// Effects a loaded scene calls for (architecture.md "Effects a scene calls for"), from the
// materials its triangles actually use and the emitters it has.
#include "scene/scene.h"

namespace quartet::gltf {

// Sets Scene::effects.mask; Scene::effects.ignoredExtensions is left as the loader filled it.
void collectEffects(Scene& scene);

}  // namespace quartet::gltf
