#pragma once
// glTF 2.0 (.gltf with external or data-URI buffers, .glb) → Scene. Throws SceneError with one
// line naming the file and the problem for anything Quartet cannot render faithfully.
#include <string>
#include <vector>

#include "scene/load_progress.h"
#include "scene/scene.h"

namespace quartet {

// Extensions the loader understands; anything in extensionsRequired outside this list is an
// error, anything in extensionsUsed outside it is recorded in Effects::ignoredExtensions.
inline constexpr const char* kSupportedExtensions[] = {
    "KHR_materials_emissive_strength", "KHR_materials_ior",     "KHR_materials_specular",
    "KHR_materials_transmission",      "KHR_materials_volume",  "KHR_lights_punctual",
    "KHR_texture_transform",           "KHR_mesh_quantization", "EXT_mesh_gpu_instancing",
};

// How meshes drawn more than once are stored (scene/instances.h): once, placed by instances, or
// flattened into world space per draw (what instancing is checked against; more memory).
enum class GeometryLayout { Instanced, Flattened };

// environment, when enabled, lights the scene too (scene/environment.h); a scene lit only by it
// needs no light of its own. progress, when given, sees the phases up to the BVH's (which
// EmbreeBvh reports) and can cancel (LoadCancelled).
Scene loadGltfScene(const std::string& path, const EnvironmentSettings& environment = {},
                    GeometryLayout layout = GeometryLayout::Instanced,
                    const LoadProgress* progress = nullptr);

// Replaces the scene's environment (none when !environment.enabled()) without reloading its file:
// the emitters' power distribution and the effects follow. Throws SceneError (the scene left as it
// was) when the map cannot be read or the scene would be left without light.
void setEnvironment(Scene& scene, const EnvironmentSettings& environment);

// The same from the file's bytes already in memory (the fuzz target, tools/fuzz/): path names the
// file in errors, picks GLB by its extension when the magic is absent, and is the base that
// relative buffer and image URIs resolve against.
Scene loadGltfSceneFromMemory(const std::string& path, const std::vector<unsigned char>& bytes,
                              const EnvironmentSettings& environment = {},
                              GeometryLayout layout = GeometryLayout::Instanced,
                              const LoadProgress* progress = nullptr);

}  // namespace quartet
