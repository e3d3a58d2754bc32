#include "gltf_builder.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scene/gltf_loader.h"

namespace quartet::test {
namespace {

void writeBytes(const std::string& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("cannot write " + path);
}

void putBigEndian32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void putLittleEndian32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 0; s < 32; s += 8) out.push_back(static_cast<uint8_t>(v >> s));
}

// CRC-32 (ISO 3309, reflected polynomial 0xEDB88320) as PNG chunks require.
uint32_t crc32(const uint8_t* data, size_t size) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void pngChunk(std::vector<uint8_t>& png, const char* type, const std::vector<uint8_t>& data) {
  putBigEndian32(png, static_cast<uint32_t>(data.size()));
  std::vector<uint8_t> typed(type, type + 4);
  typed.insert(typed.end(), data.begin(), data.end());
  png.insert(png.end(), typed.begin(), typed.end());
  putBigEndian32(png, crc32(typed.data(), typed.size()));
}

}  // namespace

std::string base64Encode(const std::vector<uint8_t>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = static_cast<uint32_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<uint32_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::vector<uint8_t> encodePng(int width, int height, int channels, int bits,
                               const std::vector<uint16_t>& samples) {
  static const int kColourType[] = {0, 0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  std::vector<uint8_t> raw;
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < width * channels; ++x) {
      uint16_t s = samples[static_cast<size_t>(y) * width * channels + x];
      if (bits == 16) raw.push_back(static_cast<uint8_t>(s >> 8));
      raw.push_back(static_cast<uint8_t>(s & 0xFF));
    }
  }
  // zlib stream of stored deflate blocks (RFC 1950/1951) with its Adler-32.
  std::vector<uint8_t> z = {0x78, 0x01};
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - at);
    z.push_back(at + n >= raw.size() ? 1 : 0);
    z.push_back(static_cast<uint8_t>(n & 0xFF));
    z.push_back(static_cast<uint8_t>(n >> 8));
    z.push_back(static_cast<uint8_t>(~n & 0xFF));
    z.push_back(static_cast<uint8_t>((~n >> 8) & 0xFF));
    z.insert(z.end(), raw.begin() + at, raw.begin() + at + n);
    if (raw.empty()) break;
  }
  uint32_t a = 1, b = 0;
  for (uint8_t byte : raw) {
    a = (a + byte) % 65521;
    b = (b + a) % 65521;
  }
  putBigEndian32(z, (b << 16) | a);

  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  putBigEndian32(ihdr, static_cast<uint32_t>(width));
  putBigEndian32(ihdr, static_cast<uint32_t>(height));
  ihdr.push_back(static_cast<uint8_t>(bits));
  ihdr.push_back(static_cast<uint8_t>(kColourType[channels]));
  ihdr.insert(ihdr.end(), {0, 0, 0});
  pngChunk(png, "IHDR", ihdr);
  pngChunk(png, "IDAT", z);
  pngChunk(png, "IEND", {});
  return png;
}

std::string scratchDir(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path dir =
      fs::temp_directory_path() / ("quartet-scene-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

GltfBuilder::GltfBuilder() {
  doc["asset"] = {{"version", "2.0"}, {"generator", "quartet scene tests"}};
}

int GltfBuilder::addBufferView(const void* data, size_t bytes, size_t byteStride) {
  while (bin.size() % 4 != 0) bin.push_back(0);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
  if (byteStride) view["byteStride"] = byteStride;
  const auto* p = static_cast<const uint8_t*>(data);
  bin.insert(bin.end(), p, p + bytes);
  return add("bufferViews", view);
}

int GltfBuilder::addAccessor(int bufferView, int componentType, size_t count,
                             const std::string& type, size_t byteOffset, bool normalized) {
  nlohmann::json a = {{"bufferView", bufferView},
                      {"componentType", componentType},
                      {"count", count},
                      {"type", type}};
  if (byteOffset) a["byteOffset"] = byteOffset;
  if (normalized) a["normalized"] = true;
  return add("accessors", a);
}

int GltfBuilder::addPositions(const std::vector<vec3>& p) {
  int accessor = addVec3(p);
  vec3 lo(kInfinity), hi(-kInfinity);
  for (vec3 v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
  doc["accessors"][accessor]["min"] = {lo.x, lo.y, lo.z};
  doc["accessors"][accessor]["max"] = {hi.x, hi.y, hi.z};
  return accessor;
}

int GltfBuilder::addVec3(const std::vector<vec3>& v) {
  return addAccessor(addBufferView(v.data(), v.size() * sizeof(vec3)), kFloat, v.size(), "VEC3");
}
int GltfBuilder::addVec2(const std::vector<vec2>& v) {
  return addAccessor(addBufferView(v.data(), v.size() * sizeof(vec2)), kFloat, v.size(), "VEC2");
}
int GltfBuilder::addIndicesU8(const std::vector<uint8_t>& i) {
  return addAccessor(addBufferView(i.data(), i.size()), kUnsignedByte, i.size(), "SCALAR");
}
int GltfBuilder::addIndicesU16(const std::vector<uint16_t>& i) {
  return addAccessor(addBufferView(i.data(), i.size() * 2), kUnsignedShort, i.size(), "SCALAR");
}
int GltfBuilder::addIndicesU32(const std::vector<uint32_t>& i) {
  return addAccessor(addBufferView(i.data(), i.size() * 4), kUnsignedInt, i.size(), "SCALAR");
}

int GltfBuilder::add(const std::string& key, nlohmann::json value) {
  if (!doc.contains(key)) doc[key] = nlohmann::json::array();
  doc[key].push_back(std::move(value));
  return static_cast<int>(doc[key].size()) - 1;
}

int GltfBuilder::addMesh(nlohmann::json attributes, int indices, int material, int mode) {
  nlohmann::json prim = {{"attributes", std::move(attributes)}};
  if (indices >= 0) prim["indices"] = indices;
  if (material >= 0) prim["material"] = material;
  if (mode >= 0) prim["mode"] = mode;
  return add("meshes", {{"primitives", nlohmann::json::array({prim})}});
}

int GltfBuilder::addNode(nlohmann::json node) {
  return add("nodes", std::move(node));
}

void GltfBuilder::setScene(const std::vector<int>& roots) {
  doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
  doc["scene"] = 0;
}

int GltfBuilder::addPunctualLight(nlohmann::json light, nlohmann::json node) {
  useExtension("KHR_lights_punctual");
  auto& lights = doc["extensions"]["KHR_lights_punctual"]["lights"];
  if (lights.is_null()) lights = nlohmann::json::array();
  lights.push_back(std::move(light));
  node["extensions"]["KHR_lights_punctual"]["light"] = lights.size() - 1;
  return addNode(std::move(node));
}

void GltfBuilder::useExtension(const std::string& name, bool required) {
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    if (std::string(key) == "extensionsRequired" && !required) continue;
    if (!doc.contains(key)) doc[key] = nlohmann::json::array();
    bool present = false;
    for (const auto& e : doc[key]) present = present || e == name;
    if (!present) doc[key].push_back(name);
  }
}

int GltfBuilder::addQuadMesh(int material) {
  int pos = addPositions({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  int nrm = addVec3({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  int idx = addIndicesU16({0, 1, 2, 0, 2, 3});
  return addMesh({{"POSITION", pos}, {"NORMAL", nrm}}, idx, material);
}

nlohmann::json GltfBuilder::finalDoc(const std::string& bufferUri) const {
  nlohmann::json d = doc;
  if (!bin.empty()) {
    nlohmann::json buffer = {{"byteLength", bin.size()}};
    if (!bufferUri.empty()) buffer["uri"] = bufferUri;
    d["buffers"] = nlohmann::json::array({buffer});
  }
  return d;
}

std::string GltfBuilder::writeGltf(const std::string& path) const {
  std::string text = finalDoc("data:application/octet-stream;base64," + base64Encode(bin)).dump(1);
  writeBytes(path, text.data(), text.size());
  return path;
}

std::string GltfBuilder::writeGltfWithBin(const std::string& path,
                                          const std::string& binName) const {
  std::string text = finalDoc(binName).dump(1);
  writeBytes(path, text.data(), text.size());
  writeBytes((std::filesystem::path(path).parent_path() / binName).string(), bin.data(),
             bin.size());
  return path;
}

// GLB container (glTF 2.0 §4.4): 12-byte header, JSON chunk padded with spaces, BIN chunk
// padded with zeros, all little-endian.
std::string GltfBuilder::writeGlb(const std::string& path) const {
  std::string json = finalDoc("").dump();
  while (json.size() % 4 != 0) json += ' ';
  std::vector<uint8_t> payload = bin;
  while (payload.size() % 4 != 0) payload.push_back(0);
  std::vector<uint8_t> glb;
  const uint32_t total =
      12 + 8 + static_cast<uint32_t>(json.size()) + (payload.empty() ? 0 : 8 + payload.size());
  glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
  putLittleEndian32(glb, 2);
  putLittleEndian32(glb, total);
  putLittleEndian32(glb, static_cast<uint32_t>(json.size()));
  putLittleEndian32(glb, 0x4E4F534Au);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  if (!payload.empty()) {
    putLittleEndian32(glb, static_cast<uint32_t>(payload.size()));
    putLittleEndian32(glb, 0x004E4942u);  // "BIN\0"
    glb.insert(glb.end(), payload.begin(), payload.end());
  }
  writeBytes(path, glb.data(), glb.size());
  return path;
}

GltfBuilder litBuilder() {
  GltfBuilder b;
  b.addPunctualLight({{"type", "point"}}, {{"translation", {0, 0, 5}}});
  return b;
}

void rootsAll(GltfBuilder& b) {
  std::vector<int> roots;
  for (size_t i = 0; i < b.doc["nodes"].size(); ++i) roots.push_back(static_cast<int>(i));
  b.setScene(roots);
}

Scene load(const GltfBuilder& b, const std::string& name, GeometryLayout layout) {
  return loadGltfScene(b.writeGltf(scratchDir(name) + "/scene.gltf"), {}, layout);
}

void expectVecNear(vec3 a, vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

bool hasWarningContaining(const Scene& s, const std::string& text) {
  for (const auto& w : s.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace quartet::test
