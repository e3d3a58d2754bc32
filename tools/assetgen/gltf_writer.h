#pragma once
// A glTF 2.0 document under construction: named materials, one single-primitive mesh node per
// material group (geometry already in world space), one perspective camera node. `write` emits
// NAME.gltf (JSON) and NAME.bin (little-endian float32 attributes, uint32 indices) so that the
// same document always gives the same bytes.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "mesh_builder.h"

namespace quartet::assetgen {

// Metallic-roughness parameters plus the KHR extensions Quartet reads. Optional fields are
// written only when set, so extensionsUsed lists exactly what the materials use.
struct MaterialSpec {
  std::string name;
  glm::dvec3 baseColor{1.0};
  double metallic = 0.0;
  double roughness = 1.0;
  std::optional<double> specularFactor;  // KHR_materials_specular
  std::optional<double> transmission;    // KHR_materials_transmission
  std::optional<double> ior;             // KHR_materials_ior
  glm::dvec3 emissiveFactor{0.0};        // each channel in [0, 1] as glTF requires
  double emissiveStrength = 1.0;         // KHR_materials_emissive_strength, with any emission
};

// Lambertian: metallic 0 and no specular layer (KHR_materials_specular specularFactor 0).
MaterialSpec diffuseMaterial(std::string name, glm::dvec3 albedo);
// A black Lambertian emitter of radiance emissiveFactor × strength.
MaterialSpec emitterMaterial(std::string name, glm::dvec3 emissiveFactor, double strength);
// Smooth clear dielectric: full transmission, roughness 0.
MaterialSpec glassMaterial(std::string name, double ior);
// Perfect specular conductor: metallic 1, roughness 0.
MaterialSpec mirrorMaterial(std::string name, glm::dvec3 reflectance);

struct CameraSpec {
  std::string name = "main";
  glm::dvec3 position{0.0};
  glm::dvec3 target{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double yfov = 0.8;  // radians
  double aspectRatio = 1.0;
  double znear = 0.01;
};

struct WrittenScene {
  std::filesystem::path gltfPath, binPath;
  size_t triangles = 0;
  size_t gltfBytes = 0, binBytes = 0;
};

class GltfDocument {
 public:
  explicit GltfDocument(std::string description) : description_(std::move(description)) {}

  // Returns the material index.
  int addMaterial(MaterialSpec material);
  void addMesh(std::string name, const MeshBuilder& mesh, int material);
  void setCamera(CameraSpec camera) { camera_ = std::move(camera); }
  // Free-form facts for tests and readers (e.g. the furnace's exact radiance), in scenes[0].extras.
  void setExtra(const std::string& key, nlohmann::ordered_json value);

  size_t triangleCount() const;
  // Writes dir/stem.gltf and dir/stem.bin; throws std::runtime_error when a file cannot be written.
  WrittenScene write(const std::filesystem::path& dir, const std::string& stem) const;

 private:
  struct NamedMesh {
    std::string name;
    MeshData data;
    int material;
  };
  nlohmann::ordered_json materialJson(const MaterialSpec& m) const;
  nlohmann::ordered_json cameraNodeJson() const;
  std::vector<std::string> extensionsUsed() const;

  std::string description_;
  std::vector<MaterialSpec> materials_;
  std::vector<NamedMesh> meshes_;
  CameraSpec camera_;
  nlohmann::ordered_json extras_ = nlohmann::ordered_json::object();
};

}  // namespace quartet::assetgen
