#include "scene/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <vector>

#include "scene/gltf_cameras.h"
#include "scene/gltf_context.h"
#include "scene/gltf_effects.h"
#include "scene/gltf_geometry.h"
#include "scene/gltf_lights.h"
#include "scene/gltf_materials.h"
#include "scene/gltf_nodes.h"
#include "scene/gltf_placement.h"

namespace quartet {
namespace {

namespace fs = std::filesystem;

// Appends the wall time since the previous mark (or construction) as phase `name`, and tells the
// observer the next phase has started at `next` of the whole load.
class PhaseClock {
 public:
  PhaseClock(Scene& scene, const LoadProgress* progress) : scene_(scene), progress_(progress) {}
  void mark(const char* name, const char* nextPhase, double next) {
    const auto now = std::chrono::steady_clock::now();
    scene_.loadPhases.push_back({name, std::chrono::duration<double>(now - last_).count()});
    last_ = now;
    if (progress_) progress_->at(nextPhase, next);
  }
  const LoadProgress* progress() const { return progress_; }

 private:
  Scene& scene_;
  const LoadProgress* progress_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// tinygltf reports several problems as newline-separated text, sometimes quoting a whole data
// URI: one line, whitespace collapsed, bounded length.
std::string condense(const std::string& text) {
  std::string out;
  bool pendingSeparator = false;
  for (char ch : text) {
    if (ch == '\n' || ch == '\r') {
      pendingSeparator = !out.empty();
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(ch)) && (out.empty() || out.back() == ' '))
      continue;
    if (pendingSeparator) {
      while (!out.empty() && out.back() == ' ') out.pop_back();
      out += "; ";
      pendingSeparator = false;
    }
    out += std::isspace(static_cast<unsigned char>(ch)) ? ' ' : ch;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  constexpr size_t kMaxLength = 240;
  if (out.size() > kMaxLength) out = out.substr(0, kMaxLength) + "...";
  return out.empty() ? "unknown error" : out;
}

std::vector<unsigned char> readWholeFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw SceneError(path, "file not found");
  if (fs::is_directory(status)) throw SceneError(path, "is a directory, not a glTF file");
  if (!fs::is_regular_file(status)) throw SceneError(path, "is not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw SceneError(path, "cannot read file size: " + ec.message());
  if (size == 0) throw SceneError(path, "file is empty");
  // tinygltf takes 32-bit lengths, and GLB cannot exceed 4 GB.
  if (size > std::numeric_limits<uint32_t>::max())
    throw SceneError(path, "file is larger than 4 GB");
  std::vector<unsigned char> bytes(size);
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size)))
    throw SceneError(path, "cannot read file");
  return bytes;
}

bool hasGlbExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".glb";
}

void addToolWarnings(const std::string& text, std::vector<std::string>& warnings) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = condense(text.substr(start, end - start));
    if (line != "unknown error") warnings.push_back("tinygltf: " + line);
    start = end + 1;
  }
}

// The magic decides (a .gltf may hold GLB bytes); a .glb without the magic is a broken GLB.
tinygltf::Model parseModel(const std::string& path, const std::vector<unsigned char>& bytes,
                           std::vector<std::string>& warnings) {
  const bool magic = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const bool binary = magic || hasGlbExtension(path);
  // GLB header (glTF 2.0 §4.4.2): magic, version 2, total length — checked here because
  // tinygltf 2.7 ignores the version and reports a length mismatch without numbers.
  if (magic && bytes.size() < 20)
    throw SceneError(path, "invalid GLB: " + std::to_string(bytes.size()) +
                               " bytes is shorter than the GLB header and first chunk header");
  if (magic) {
    uint32_t version, length;
    std::memcpy(&version, bytes.data() + 4, 4);
    std::memcpy(&length, bytes.data() + 8, 4);
    if (version != 2)
      throw SceneError(path,
                       "invalid GLB: unsupported container version " + std::to_string(version));
    if (length != bytes.size())
      throw SceneError(path, "invalid GLB: header length " + std::to_string(length) +
                                 " differs from the file size " + std::to_string(bytes.size()));
  }
  std::string base = fs::path(path).parent_path().string();
  if (base.empty()) base = ".";
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const auto length = static_cast<unsigned int>(bytes.size());
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, base)
             : loader.LoadASCIIFromString(
                   &model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), length, base);
  if (!ok) throw SceneError(path, (binary ? "invalid GLB: " : "invalid glTF: ") + condense(err));
  addToolWarnings(warn, warnings);
  addToolWarnings(err, warnings);  // non-fatal notes tinygltf leaves in err on success
  return model;
}

bool supported(const std::string& extension) {
  for (const char* s : kSupportedExtensions)
    if (extension == s) return true;
  return false;
}

void checkExtensions(gltf::Context& ctx) {
  for (const std::string& e : ctx.model.extensionsRequired)
    if (!supported(e)) ctx.fail("requires extension " + e + ", which Quartet does not support");
  for (const std::string& e : ctx.model.extensionsUsed)
    if (!supported(e)) ctx.recordIgnoredExtension(e);
}

int nodeLight(const gltf::Context& ctx, int nodeIndex) {
  const tinygltf::Node& n = ctx.model.nodes[nodeIndex];
  auto it = n.extensions.find("KHR_lights_punctual");
  if (it == n.extensions.end()) return -1;
  const tinygltf::Value& ext = it->second;
  const std::string what = gltf::describeObject("node", nodeIndex, n.name);
  if (!ext.IsObject() || !ext.Has("light") || !ext.Get("light").IsNumber())
    ctx.fail(what + ": KHR_lights_punctual has no light index");
  const double light = ext.Get("light").GetNumberAsDouble();
  if (!(light >= 0.0) || light >= static_cast<double>(ctx.model.lights.size()))
    ctx.fail(what + " refers to light " + std::to_string(light) + ", which does not exist");
  return static_cast<int>(light);
}

struct CameraNode {
  int node;
  glm::dmat4 world;
};

void buildScene(gltf::Context& ctx, const EnvironmentSettings& environment, GeometryLayout layout,
                PhaseClock& clock) {
  Scene& scene = ctx.scene;
  const auto& model = ctx.model;
  checkExtensions(ctx);
  if (!model.animations.empty()) ctx.warn("animations are ignored (static scene at rest pose)");
  gltf::convertMaterials(ctx);
  clock.mark("materials and textures", "geometry", kLoadGeometryStart);
  gltf::validateNodeGraph(ctx);

  gltf::GeometryStats stats;
  std::vector<CameraNode> cameraNodes;
  std::vector<gltf::PunctualLightNode> lightNodes;
  std::vector<gltf::MeshDraw> draws;
  gltf::walkNodes(ctx, gltf::sceneRoots(ctx), [&](int index, const glm::dmat4& world) {
    const tinygltf::Node& n = model.nodes[index];
    if (n.mesh >= 0) {
      if (static_cast<size_t>(n.mesh) >= model.meshes.size())
        ctx.fail(gltf::describeObject("node", index, n.name) + " refers to mesh " +
                 std::to_string(n.mesh) + ", which does not exist");
      if (n.skin >= 0) ctx.warnOnce("skins are ignored (meshes drawn in their bind pose)");
      gltf::collectDraws(ctx, index, world, &draws);
    }
    if (n.camera >= 0) cameraNodes.push_back({index, world});
    const int light = nodeLight(ctx, index);
    if (light >= 0) lightNodes.push_back({index, light, world});
  });
  gltf::placeDraws(ctx, draws, layout, stats, clock.progress());
  gltf::reportDegenerates(ctx, stats);

  std::stable_sort(cameraNodes.begin(), cameraNodes.end(),
                   [](const CameraNode& a, const CameraNode& b) { return a.node < b.node; });
  for (const CameraNode& c : cameraNodes) gltf::addNodeCamera(ctx, c.node, c.world);

  if (scene.triangles.empty()) ctx.fail("scene has no triangles");
  clock.mark("geometry", "lights", kLoadLightsStart);

  gltf::addAreaLights(ctx);
  gltf::addPunctualLights(ctx, lightNodes);
  if (environment.enabled()) gltf::addEnvironmentLight(scene, environment);
  if (scene.lights.empty())
    ctx.fail(
        "scene has no lights (no emissive triangle, no KHR_lights_punctual light and no "
        "environment given)");
  gltf::buildLightDistribution(scene);
  if (!(scene.lightPower.total() > 0.0))
    ctx.fail("scene has no lights with positive power (every emitter is black)");
  gltf::collectEffects(scene);
  clock.mark("lights", "BVH", kLoadBvhStart);
}

}  // namespace

void setEnvironment(Scene& scene, const EnvironmentSettings& environment) {
  Scene next;  // only the lighting is rebuilt; geometry and materials stay where they are
  next.lights = scene.lights;
  if (scene.environmentLight >= 0) next.lights.erase(next.lights.begin() + scene.environmentLight);
  next.bounds = scene.bounds;
  if (environment.enabled()) gltf::addEnvironmentLight(next, environment);
  if (next.lights.empty())
    throw SceneError(scene.path, "scene has no lights without an environment");
  gltf::buildLightDistribution(next);
  if (!(next.lightPower.total() > 0.0) || !std::isfinite(next.lightPower.total()))
    throw SceneError(scene.path, "scene has no lights with positive power without an environment");
  scene.lights = std::move(next.lights);
  scene.lightPower = std::move(next.lightPower);
  scene.environment = std::move(next.environment);
  scene.environmentLight = next.environmentLight;
  gltf::collectEffects(scene);
}

Scene loadGltfScene(const std::string& path, const EnvironmentSettings& environment,
                    GeometryLayout layout, const LoadProgress* progress) {
  std::vector<unsigned char> bytes;
  const auto start = std::chrono::steady_clock::now();
  if (progress) progress->at("read", 0.0);
  try {
    bytes = readWholeFile(path);
  } catch (const std::bad_alloc&) {
    throw SceneError(path, "out of memory while loading (scene too large)");
  }
  const double read =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Scene scene = loadGltfSceneFromMemory(path, bytes, environment, layout, progress);
  scene.loadPhases.insert(scene.loadPhases.begin(), {"read", read});
  return scene;
}

Scene loadGltfSceneFromMemory(const std::string& path, const std::vector<unsigned char>& bytes,
                              const EnvironmentSettings& environment, GeometryLayout layout,
                              const LoadProgress* progress) {
  Scene scene;
  scene.path = path;
  try {
    if (bytes.empty()) throw SceneError(path, "file is empty");
    if (bytes.size() > std::numeric_limits<uint32_t>::max())
      throw SceneError(path, "file is larger than 4 GB");
    PhaseClock clock(scene, progress);
    if (progress) progress->at("parse", kLoadParseStart);
    const tinygltf::Model model = parseModel(path, bytes, scene.warnings);
    // tinygltf decodes the images here too.
    clock.mark("parse", "materials and textures", kLoadMaterialsStart);
    gltf::Context ctx(path, model, scene);
    buildScene(ctx, environment, layout, clock);
  } catch (const std::bad_alloc&) {
    throw SceneError(path, "out of memory while loading (scene too large)");
  } catch (const std::length_error&) {
    throw SceneError(path, "scene too large to load");
  }
  return scene;
}

}  // namespace quartet
