#pragma once
// Shipped scenes with some meshes drawn more than once, written to a scratch folder: loaded
// Instanced and Flattened (gltf_loader.h) they are the same scene stored two ways.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace quartet::test {

// assets/scenes/<name> with `extraNodes` appended as roots and node `node` given `matrix`
// (column-major, empty to keep its own), written beside a copy of its buffer.
inline std::string writeSceneVariant(const std::string& name, const std::string& variant,
                                     const nlohmann::json& extraNodes, int node = -1,
                                     const nlohmann::json& matrix = {}) {
  namespace fs = std::filesystem;
  const fs::path source = fs::path(QUARTET_ASSETS_DIR) / "scenes" / name;
  nlohmann::json doc = nlohmann::json::parse(std::ifstream(source));
  if (node >= 0) doc["nodes"][node]["matrix"] = matrix;
  for (const auto& n : extraNodes) {
    doc["scenes"][0]["nodes"].push_back(doc["nodes"].size());
    doc["nodes"].push_back(n);
  }
  const fs::path dir = fs::temp_directory_path() / ("quartet-" + variant);
  fs::create_directories(dir);
  const std::string bin = doc["buffers"][0]["uri"];
  fs::copy_file(source.parent_path() / bin, dir / bin, fs::copy_options::overwrite_existing);
  const fs::path out = dir / name;
  std::ofstream(out) << doc.dump(1);
  return out.string();
}

// The Cornell box with its short block drawn again mirrored in x and half as tall, and its
// ceiling light drawn again mirrored and moved towards the camera: two prototypes, four instances.
inline std::string instancedCornellBox() {
  const nlohmann::json mirroredBlock = {
      {"mesh", 5}, {"matrix", {-1, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0.556, 0, -0.03, 1}}};
  const nlohmann::json mirroredLight = {
      {"mesh", 3}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.556, 0, -0.16, 1}}};
  return writeSceneVariant("cornell-box.gltf", "instanced-cornell",
                           nlohmann::json::array({mirroredBlock, mirroredLight}));
}

// The furnace sphere (emissive, ρ = 0.5, around the camera) drawn mirrored, rotated and scaled
// unevenly, plus a second copy far outside it: the closed shape the camera sits in is an
// instance with a non-uniform, negative-determinant transform.
inline std::string instancedFurnace() {
  // Columns: x → 1.3·y, y → 0.8·x, z → 1.1·z: a swap of x and y (determinant < 0), scaled.
  const nlohmann::json matrix = {0, 1.3, 0, 0, 0.8, 0, 0, 0, 0, 0, 1.1, 0, 0.05, -0.1, 0.02, 1};
  const nlohmann::json farCopy = {{"mesh", 0}, {"translation", {10, 0, 0}}};
  return writeSceneVariant("furnace.gltf", "instanced-furnace", nlohmann::json::array({farCopy}), 0,
                           matrix);
}

}  // namespace quartet::test
