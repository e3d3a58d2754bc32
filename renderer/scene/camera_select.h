#pragma once
// Picks the camera a render uses: `--camera N|NAME`, default the first glTF camera; a scene
// without cameras gets one framing its bounds, with a warning.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace quartet {

// spec: "" (first camera), a decimal index, or a camera name. Throws SceneError for a camera the
// scene does not have. Appends a warning when it has to make up a camera.
Camera selectCamera(const Scene& scene, const std::string& spec,
                    std::vector<std::string>* warnings);

}  // namespace quartet
