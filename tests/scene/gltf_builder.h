#pragma once
// Builds small glTF 2.0 files for the loader tests: one binary buffer, written as a base64
// data URI (.gltf), an external .bin, or a GLB container.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "math/vec.h"
#include "scene/gltf_loader.h"
#include "scene/scene.h"

namespace quartet::test {

inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;

std::string base64Encode(const std::vector<uint8_t>& bytes);
// Uncompressed (stored-deflate) PNG, 8 or 16 bits per channel, 1–4 channels, row-major from
// the top; `samples` holds width·height·channels values in [0, 2^bits).
std::vector<uint8_t> encodePng(int width, int height, int channels, int bits,
                               const std::vector<uint16_t>& samples);
// A fresh directory under the system temp dir for one test.
std::string scratchDir(const std::string& name);

class GltfBuilder {
 public:
  nlohmann::json doc;
  std::vector<uint8_t> bin;

  GltfBuilder();

  int addBufferView(const void* data, size_t bytes, size_t byteStride = 0);
  int addAccessor(int bufferView, int componentType, size_t count, const std::string& type,
                  size_t byteOffset = 0, bool normalized = false);
  int addPositions(const std::vector<vec3>& p);
  int addVec3(const std::vector<vec3>& v);
  int addVec2(const std::vector<vec2>& v);
  int addIndicesU8(const std::vector<uint8_t>& i);
  int addIndicesU16(const std::vector<uint16_t>& i);
  int addIndicesU32(const std::vector<uint32_t>& i);

  // Appends to doc[key] and returns the new element's index.
  int add(const std::string& key, nlohmann::json value);
  // A mesh with one primitive; attributes maps names to accessors.
  int addMesh(nlohmann::json attributes, int indices = -1, int material = -1, int mode = -1);
  int addNode(nlohmann::json node);
  void setScene(const std::vector<int>& roots);
  int addMaterial(nlohmann::json material) { return add("materials", std::move(material)); }
  // A KHR_lights_punctual light on a new node (not added to any scene unless asked).
  int addPunctualLight(nlohmann::json light, nlohmann::json node = nlohmann::json::object());
  void useExtension(const std::string& name, bool required = false);

  // A unit quad in z = 0 facing +z (two triangles), as a mesh.
  int addQuadMesh(int material = -1);

  std::string writeGltf(const std::string& path) const;  // buffer as data URI
  std::string writeGltfWithBin(const std::string& path, const std::string& binName) const;
  std::string writeGlb(const std::string& path) const;

 private:
  nlohmann::json finalDoc(const std::string& bufferUri) const;
};

// A builder whose node 0 is a point light at (0, 0, 5), so scenes load without emitters.
GltfBuilder litBuilder();
// Makes every node so far a root of scene 0.
void rootsAll(GltfBuilder& b);
// Writes `b` as scratchDir(name)/scene.gltf and loads it.
Scene load(const GltfBuilder& b, const std::string& name,
           GeometryLayout layout = GeometryLayout::Instanced);
void expectVecNear(vec3 a, vec3 b, float tol = 1e-5f);
bool hasWarningContaining(const Scene& s, const std::string& text);

}  // namespace quartet::test
