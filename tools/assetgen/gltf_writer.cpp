#include "gltf_writer.h"

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

namespace quartet::assetgen {

using json = nlohmann::ordered_json;

namespace {

constexpr int kFloat = 5126;        // glTF componentType FLOAT
constexpr int kUnsignedInt = 5125;  // glTF componentType UNSIGNED_INT
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

json rgb(glm::dvec3 c) {
  return json::array({c.x, c.y, c.z});
}

// Derived numbers (camera rotation) are snapped to a fixed grid so that last-bit libm
// differences cannot change the text; 1e-12 is far below float precision.
double snapped(double x) {
  return std::round(x * 1e12) / 1e12 + 0.0;
}

class ByteSink {
 public:
  size_t size() const { return bytes_.size(); }
  void putU32(uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) bytes_.push_back(uint8_t((v >> shift) & 0xffu));
  }
  void putF32(float f) { putU32(std::bit_cast<uint32_t>(f)); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

void writeFile(const std::filesystem::path& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

MaterialSpec diffuseMaterial(std::string name, glm::dvec3 albedo) {
  MaterialSpec m;
  m.name = std::move(name);
  m.baseColor = albedo;
  m.specularFactor = 0.0;
  return m;
}

MaterialSpec emitterMaterial(std::string name, glm::dvec3 emissiveFactor, double strength) {
  MaterialSpec m = diffuseMaterial(std::move(name), glm::dvec3(0.0));
  m.emissiveFactor = emissiveFactor;
  m.emissiveStrength = strength;
  return m;
}

MaterialSpec glassMaterial(std::string name, double ior) {
  MaterialSpec m;
  m.name = std::move(name);
  m.roughness = 0.0;
  m.transmission = 1.0;
  m.ior = ior;
  return m;
}

MaterialSpec mirrorMaterial(std::string name, glm::dvec3 reflectance) {
  MaterialSpec m;
  m.name = std::move(name);
  m.baseColor = reflectance;
  m.metallic = 1.0;
  m.roughness = 0.0;
  return m;
}

int GltfDocument::addMaterial(MaterialSpec material) {
  materials_.push_back(std::move(material));
  return static_cast<int>(materials_.size() - 1);
}

void GltfDocument::addMesh(std::string name, const MeshBuilder& mesh, int material) {
  meshes_.push_back({std::move(name), mesh.data(), material});
}

void GltfDocument::setExtra(const std::string& key, json value) {
  extras_[key] = std::move(value);
}

size_t GltfDocument::triangleCount() const {
  size_t n = 0;
  for (const NamedMesh& m : meshes_) n += m.data.triangleCount();
  return n;
}

json GltfDocument::materialJson(const MaterialSpec& m) const {
  json out;
  out["name"] = m.name;
  out["pbrMetallicRoughness"] = {
      {"baseColorFactor", json::array({m.baseColor.x, m.baseColor.y, m.baseColor.z, 1.0})},
      {"metallicFactor", m.metallic},
      {"roughnessFactor", m.roughness}};
  json extensions = json::object();
  const bool emissive = m.emissiveFactor != glm::dvec3(0.0);
  if (emissive) {
    out["emissiveFactor"] = rgb(m.emissiveFactor);
    extensions["KHR_materials_emissive_strength"] = {{"emissiveStrength", m.emissiveStrength}};
  }
  if (m.ior) extensions["KHR_materials_ior"] = {{"ior", *m.ior}};
  if (m.specularFactor)
    extensions["KHR_materials_specular"] = {{"specularFactor", *m.specularFactor}};
  if (m.transmission)
    extensions["KHR_materials_transmission"] = {{"transmissionFactor", *m.transmission}};
  if (!extensions.empty()) out["extensions"] = std::move(extensions);
  return out;
}

std::vector<std::string> GltfDocument::extensionsUsed() const {
  std::set<std::string> names;
  for (const MaterialSpec& m : materials_) {
    const json material = materialJson(m);
    if (!material.contains("extensions")) continue;
    for (const auto& [key, value] : material["extensions"].items()) names.insert(key);
  }
  return {names.begin(), names.end()};
}

json GltfDocument::cameraNodeJson() const {
  // glTF cameras look down local −z with +y up: the node's rotation has columns right, up and
  // −forward.
  const glm::dvec3 forward = glm::normalize(camera_.target - camera_.position);
  const glm::dvec3 side = glm::cross(forward, camera_.up);
  if (!(glm::length(side) > 1e-9)) throw std::runtime_error("camera up is parallel to its view");
  const glm::dvec3 right = glm::normalize(side);
  const glm::dvec3 up = glm::cross(right, forward);
  glm::dquat q = glm::quat_cast(glm::dmat3(right, up, -forward));
  if (q.w < 0.0) q = -q;
  return {{"name", camera_.name},
          {"camera", 0},
          {"rotation", json::array({snapped(q.x), snapped(q.y), snapped(q.z), snapped(q.w)})},
          {"translation", rgb(camera_.position)}};
}

WrittenScene GltfDocument::write(const std::filesystem::path& dir, const std::string& stem) const {
  ByteSink bin;
  json accessors = json::array(), bufferViews = json::array(), meshes = json::array();
  json nodes = json::array();

  auto addView = [&](size_t begin, int target) {
    bufferViews.push_back({{"buffer", 0},
                           {"byteOffset", begin},
                           {"byteLength", bin.size() - begin},
                           {"target", target}});
    return bufferViews.size() - 1;
  };
  auto addVec3 = [&](const std::vector<glm::vec3>& values, bool bounds) {
    const size_t begin = bin.size();
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : values) {
      for (int k = 0; k < 3; ++k) bin.putF32(v[k]);
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    json accessor = {{"bufferView", addView(begin, kArrayBuffer)},
                     {"componentType", kFloat},
                     {"count", values.size()},
                     {"type", "VEC3"}};
    if (bounds) {
      accessor["min"] = json::array({double(lo.x), double(lo.y), double(lo.z)});
      accessor["max"] = json::array({double(hi.x), double(hi.y), double(hi.z)});
    }
    accessors.push_back(std::move(accessor));
    return accessors.size() - 1;
  };

  for (size_t i = 0; i < meshes_.size(); ++i) {
    const NamedMesh& mesh = meshes_[i];
    const size_t position = addVec3(mesh.data.positions, true);
    const size_t normal = addVec3(mesh.data.normals, false);

    size_t begin = bin.size();
    for (const glm::vec2& uv : mesh.data.uvs) {
      bin.putF32(uv.x);
      bin.putF32(uv.y);
    }
    accessors.push_back({{"bufferView", addView(begin, kArrayBuffer)},
                         {"componentType", kFloat},
                         {"count", mesh.data.uvs.size()},
                         {"type", "VEC2"}});
    const size_t uv = accessors.size() - 1;

    begin = bin.size();
    for (uint32_t index : mesh.data.indices) bin.putU32(index);
    accessors.push_back({{"bufferView", addView(begin, kElementArrayBuffer)},
                         {"componentType", kUnsignedInt},
                         {"count", mesh.data.indices.size()},
                         {"type", "SCALAR"}});
    const size_t indices = accessors.size() - 1;

    json attributes = {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}};
    meshes.push_back({{"name", mesh.name},
                      {"primitives", json::array({{{"attributes", std::move(attributes)},
                                                   {"indices", indices},
                                                   {"material", mesh.material}}})}});
    nodes.push_back({{"name", mesh.name}, {"mesh", i}});
  }
  nodes.push_back(cameraNodeJson());

  json sceneNodes = json::array();
  for (size_t i = 0; i < nodes.size(); ++i) sceneNodes.push_back(i);
  json extras = {{"description", description_}};
  extras.update(extras_);

  json materials = json::array();
  for (const MaterialSpec& m : materials_) materials.push_back(materialJson(m));

  const std::string binName = stem + ".bin";
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "quartet-assetgen"}};
  const std::vector<std::string> used = extensionsUsed();
  if (!used.empty()) doc["extensionsUsed"] = used;
  doc["scene"] = 0;
  doc["scenes"] = json::array(
      {{{"name", stem}, {"nodes", std::move(sceneNodes)}, {"extras", std::move(extras)}}});
  doc["nodes"] = std::move(nodes);
  doc["cameras"] = json::array({{{"name", camera_.name},
                                 {"type", "perspective"},
                                 {"perspective",
                                  {{"aspectRatio", camera_.aspectRatio},
                                   {"yfov", camera_.yfov},
                                   {"znear", camera_.znear}}}}});
  doc["meshes"] = std::move(meshes);
  doc["materials"] = std::move(materials);
  doc["accessors"] = std::move(accessors);
  doc["bufferViews"] = std::move(bufferViews);
  doc["buffers"] = json::array({{{"uri", binName}, {"byteLength", bin.size()}}});

  WrittenScene written;
  written.gltfPath = dir / (stem + ".gltf");
  written.binPath = dir / binName;
  const std::string text = doc.dump(1) + "\n";
  writeFile(written.gltfPath, text.data(), text.size());
  writeFile(written.binPath, bin.bytes().data(), bin.size());
  written.triangles = triangleCount();
  written.gltfBytes = text.size();
  written.binBytes = bin.size();
  return written;
}

}  // namespace quartet::assetgen
