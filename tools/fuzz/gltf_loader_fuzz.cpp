// libFuzzer target for the glTF loader (README.md here). The loader's contract
// (scene/gltf_loader.h): any input either loads into a consistent Scene or throws SceneError
// with one line naming the file. Anything else is a finding: a sanitizer report, another
// exception escaping (libFuzzer reports it as a crash), a hang, or one of the checks below.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace {

// Relative buffer URIs resolve against QUARTET_FUZZ_BASE_DIR, where CMake links every .bin of
// the seed corpus, so seeds with external buffers load completely.
const std::string kInputPath = QUARTET_FUZZ_BASE_DIR "/input.gltf";

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "gltf_loader_fuzz: %s\n", what.c_str());
  std::abort();
}

bool finite(const quartet::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// What the renderer indexes without checking once a scene has loaded.
void checkScene(const quartet::Scene& s) {
  const size_t vertices = s.positions.size();
  if (s.normals.size() != vertices || s.uv0.size() != vertices || s.uv1.size() != vertices)
    finding("per-vertex arrays differ in length");
  if (s.triMaterial.size() != s.triangles.size() || s.triLight.size() != s.triangles.size())
    finding("per-triangle arrays differ in length");
  if (s.triangles.empty() || s.lights.empty())
    finding("loaded a scene without triangles or lights");
  for (const quartet::vec3& p : s.positions)
    if (!finite(p)) finding("non-finite vertex position");
  for (const quartet::vec3& n : s.normals)
    if (!finite(n)) finding("non-finite vertex normal");
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    const quartet::uvec3& tri = s.triangles[t];
    if (tri.x >= vertices || tri.y >= vertices || tri.z >= vertices)
      finding("triangle index out of range");
    if (s.triMaterial[t] >= s.materials.size()) finding("triangle material out of range");
    if (s.triLight[t] < -1 || s.triLight[t] >= static_cast<int32_t>(s.lights.size()))
      finding("triangle light out of range");
  }
  if (s.lightPower.size() != s.lights.size() || !(s.lightPower.total() > 0.0) ||
      !std::isfinite(s.lightPower.total()))
    finding("light power distribution is not a finite positive pmf over the lights");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  try {
    checkScene(quartet::loadGltfSceneFromMemory(kInputPath, bytes));
  } catch (const quartet::SceneError& e) {
    const std::string message = e.what();
    if (message.rfind(kInputPath + ": ", 0) != 0)
      finding("error does not name the file: " + message);
    if (message.find('\n') != std::string::npos) finding("error is not one line: " + message);
  }
  return 0;
}
