#include "scene/gltf_accessors.h"

#include <cstring>

namespace quartet::gltf {
namespace {

std::string componentTypeName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "invalid component type " + std::to_string(type);
  }
}

// glTF 2.0 allows exactly these six component types (§3.6.2.2); tinygltf also lets INT and
// DOUBLE through.
int componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // accessors need not be aligned in a malformed file
  return v;
}

// Normalized integer → float by the glTF 2.0 specification's table of normalized-integer
// conversions, e.g. f = max(c / 127, −1) for signed bytes.
float readComponent(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      float c = load<uint8_t>(p);
      return normalized ? c / 255.f : c;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      float c = load<int8_t>(p);
      return normalized ? std::max(c / 127.f, -1.f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      float c = load<uint16_t>(p);
      return normalized ? c / 65535.f : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      float c = load<int16_t>(p);
      return normalized ? std::max(c / 32767.f, -1.f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return static_cast<float>(load<uint32_t>(p));
    default:
      return 0.f;
  }
}

std::string label(int accessorIndex, const std::string& what) {
  return "accessor " + std::to_string(accessorIndex) + " (" + what + ")";
}

// The layout rules of a use are checked before bounds, so that e.g. FLOAT indices are reported
// as such rather than as whatever size mismatch they cause.
const tinygltf::Accessor& accessorAt(const Context& ctx, int accessorIndex,
                                     const std::string& what) {
  if (accessorIndex < 0 || static_cast<size_t>(accessorIndex) >= ctx.model.accessors.size())
    ctx.fail(what + " refers to accessor " + std::to_string(accessorIndex) +
             ", which does not exist");
  return ctx.model.accessors[accessorIndex];
}

void expectShape(const Context& ctx, int accessorIndex, const std::string& what, int components,
                 const char* typeName) {
  const tinygltf::Accessor& a = accessorAt(ctx, accessorIndex, what);
  const int actual = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (actual != components)
    ctx.fail(label(accessorIndex, what) + " must be " + typeName + ", has " +
             std::to_string(actual) + " components");
}

int componentTypeOf(const Context& ctx, int accessorIndex) {
  return ctx.model.accessors[accessorIndex].componentType;
}

}  // namespace

AccessorView viewAccessor(const Context& ctx, int accessorIndex, const std::string& what) {
  const auto& model = ctx.model;
  const tinygltf::Accessor& a = accessorAt(ctx, accessorIndex, what);
  const std::string name = label(accessorIndex, what);
  if (a.sparse.isSparse) ctx.fail(name + " is sparse; sparse accessors are not supported");

  AccessorView v;
  v.count = a.count;
  v.componentType = a.componentType;
  v.normalized = a.normalized;
  v.components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const int size = componentSize(a.componentType);
  if (size == 0) ctx.fail(name + " has invalid component type " + std::to_string(a.componentType));
  if (v.components <= 0) ctx.fail(name + " has an invalid type");
  if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model.bufferViews.size())
    ctx.fail(name + " has no valid bufferView");
  const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
    ctx.fail(name + ": bufferView " + std::to_string(a.bufferView) + " has no valid buffer");
  const size_t bufferSize = model.buffers[bv.buffer].data.size();
  // Overflow-safe form of byteOffset + byteLength <= bufferSize.
  if (bv.byteOffset > bufferSize || bv.byteLength > bufferSize - bv.byteOffset)
    ctx.fail(name + ": bufferView " + std::to_string(a.bufferView) +
             " is out of its buffer's bounds (offset " + std::to_string(bv.byteOffset) +
             ", length " + std::to_string(bv.byteLength) + ", buffer " +
             std::to_string(bufferSize) + " bytes)");

  const size_t elementSize = static_cast<size_t>(size) * v.components;
  v.stride = bv.byteStride != 0 ? bv.byteStride : elementSize;
  if (v.stride < elementSize)
    ctx.fail(name + ": byteStride " + std::to_string(v.stride) + " is smaller than the element (" +
             std::to_string(elementSize) + " bytes)");
  if (v.count == 0) return v;
  // Last element must end inside the view: byteOffset + (count−1)·stride + elementSize ≤
  // byteLength, written without overflow for any count.
  const bool fits = a.byteOffset <= bv.byteLength && elementSize <= bv.byteLength - a.byteOffset &&
                    (v.count - 1) <= (bv.byteLength - a.byteOffset - elementSize) / v.stride;
  if (!fits)
    ctx.fail(name + " is out of bounds: count " + std::to_string(v.count) + " at offset " +
             std::to_string(a.byteOffset) + " needs more than bufferView " +
             std::to_string(a.bufferView) + "'s " + std::to_string(bv.byteLength) + " bytes");
  v.data = model.buffers[bv.buffer].data.data() + bv.byteOffset + a.byteOffset;
  return v;
}

namespace {

bool usesQuantization(const Context& ctx) {
  for (const std::string& e : ctx.model.extensionsUsed)
    if (e == kMeshQuantization) return true;
  return false;
}

bool integer8or16(int t) {
  return t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         t == TINYGLTF_COMPONENT_TYPE_SHORT || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

// The component types KHR_mesh_quantization adds to an attribute: POSITION and TEXCOORD take any
// 8- or 16-bit integer, normalized or not (a node's transform or KHR_texture_transform scales
// them back); NORMAL only signed normalized ones. Core glTF allows none of them (bar TEXCOORD's
// normalized unsigned types), so a file using them without declaring the extension is refused.
enum class Quantized { Position, Normal, Texcoord };
bool quantizedAllowed(Quantized kind, int t, bool normalized) {
  switch (kind) {
    case Quantized::Position:
    case Quantized::Texcoord:
      return integer8or16(t);
    case Quantized::Normal:
      return normalized &&
             (t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_SHORT);
  }
  return false;
}

// FLOAT, or with KHR_mesh_quantization the integer types above; fails naming what is wrong.
void checkQuantizedType(const Context& ctx, int accessorIndex, const std::string& what,
                        Quantized kind, bool coreAllows) {
  const int t = componentTypeOf(ctx, accessorIndex);
  const bool normalized = ctx.model.accessors[accessorIndex].normalized;
  if (t == TINYGLTF_COMPONENT_TYPE_FLOAT || coreAllows) return;
  const std::string type =
      componentTypeName(t) + (normalized ? " (normalized)" : " (not normalized)");
  if (!quantizedAllowed(kind, t, normalized))
    ctx.fail(label(accessorIndex, what) + " has " + type + " components, which neither glTF nor " +
             kMeshQuantization + " allows here");
  if (!usesQuantization(ctx))
    ctx.fail(label(accessorIndex, what) + " has " + type + " components without declaring " +
             kMeshQuantization + " in extensionsUsed");
}

std::vector<vec3> readVec3(const Context& ctx, int accessorIndex, const std::string& what,
                           bool finiteOnly, Quantized kind) {
  expectShape(ctx, accessorIndex, what, 3, "VEC3");
  checkQuantizedType(ctx, accessorIndex, what, kind, false);
  const AccessorView v = viewAccessor(ctx, accessorIndex, what);
  const int t = v.componentType;
  const size_t size = static_cast<size_t>(componentSize(t));
  std::vector<vec3> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* e = v.element(i);
    out[i] = vec3(readComponent(e, t, v.normalized), readComponent(e + size, t, v.normalized),
                  readComponent(e + 2 * size, t, v.normalized));
    if (finiteOnly && !isFinite(out[i]))
      ctx.fail(label(accessorIndex, what) + " has a NaN or infinite value at element " +
               std::to_string(i));
  }
  return out;
}

}  // namespace

std::vector<vec3> readFloatVec3(const Context& ctx, int accessorIndex, const std::string& what) {
  return readVec3(ctx, accessorIndex, what, true, Quantized::Position);
}

std::vector<vec3> readNormals(const Context& ctx, int accessorIndex, const std::string& what) {
  return readVec3(ctx, accessorIndex, what, false, Quantized::Normal);
}

std::vector<vec2> readTexcoords(const Context& ctx, int accessorIndex, const std::string& what) {
  expectShape(ctx, accessorIndex, what, 2, "VEC2");
  const int t = componentTypeOf(ctx, accessorIndex);
  const bool normalized = ctx.model.accessors[accessorIndex].normalized;
  const bool core =
      (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
      normalized;
  checkQuantizedType(ctx, accessorIndex, what, Quantized::Texcoord, core);
  const AccessorView v = viewAccessor(ctx, accessorIndex, what);
  const size_t size = static_cast<size_t>(componentSize(t));
  std::vector<vec2> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* e = v.element(i);
    out[i] = vec2(readComponent(e, t, v.normalized), readComponent(e + size, t, v.normalized));
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
      ctx.fail(label(accessorIndex, what) + " has a NaN or infinite value at element " +
               std::to_string(i));
  }
  return out;
}

std::vector<glm::dquat> readRotations(const Context& ctx, int accessorIndex,
                                      const std::string& what) {
  expectShape(ctx, accessorIndex, what, 4, "VEC4");
  const int t = componentTypeOf(ctx, accessorIndex);
  const bool normalized = ctx.model.accessors[accessorIndex].normalized;
  if (t != TINYGLTF_COMPONENT_TYPE_FLOAT &&
      !(normalized && (t == TINYGLTF_COMPONENT_TYPE_BYTE || t == TINYGLTF_COMPONENT_TYPE_SHORT)))
    ctx.fail(label(accessorIndex, what) + " must be FLOAT or normalized BYTE/SHORT, has " +
             componentTypeName(t) + (normalized ? " (normalized)" : " (not normalized)"));
  const AccessorView v = viewAccessor(ctx, accessorIndex, what);
  const size_t size = static_cast<size_t>(componentSize(t));
  std::vector<glm::dquat> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* e = v.element(i);
    double q[4];
    for (int c = 0; c < 4; ++c) q[c] = readComponent(e + c * size, t, normalized);
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!std::isfinite(len) || !(len > 0.0))
      ctx.fail(label(accessorIndex, what) + " has a " +
               (std::isfinite(len) ? "zero quaternion" : "NaN or infinite value") + " at element " +
               std::to_string(i));
    out[i] = glm::dquat(q[3] / len, q[0] / len, q[1] / len, q[2] / len);
  }
  return out;
}

std::vector<vec3> readColors(const Context& ctx, int accessorIndex, const std::string& what) {
  const tinygltf::Accessor& a = accessorAt(ctx, accessorIndex, what);
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (components != 3 && components != 4)
    ctx.fail(label(accessorIndex, what) + " must be VEC3 or VEC4, has " +
             std::to_string(components) + " components");
  const int t = componentTypeOf(ctx, accessorIndex);
  const bool allowed =
      t == TINYGLTF_COMPONENT_TYPE_FLOAT || ((t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                              t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                                             a.normalized);
  if (!allowed)
    ctx.fail(label(accessorIndex, what) +
             " must be FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT, has " +
             componentTypeName(t) + (a.normalized ? "" : " (not normalized)"));
  const AccessorView v = viewAccessor(ctx, accessorIndex, what);
  const size_t size = static_cast<size_t>(componentSize(t));
  std::vector<vec3> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* e = v.element(i);
    // Alpha (VEC4's fourth value) is coverage, not colour: alpha modes are not supported.
    out[i] = vec3(readComponent(e, t, true), readComponent(e + size, t, true),
                  readComponent(e + 2 * size, t, true));
    if (!isFinite(out[i]))
      ctx.fail(label(accessorIndex, what) + " has a NaN or infinite value at element " +
               std::to_string(i));
    out[i] = glm::clamp(out[i], 0.f, 1.f);
  }
  return out;
}

std::vector<uint32_t> readIndices(const Context& ctx, int accessorIndex, size_t vertexCount,
                                  const std::string& what) {
  expectShape(ctx, accessorIndex, what, 1, "SCALAR");
  const int t = componentTypeOf(ctx, accessorIndex);
  if (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    ctx.fail(label(accessorIndex, what) +
             " must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, has " + componentTypeName(t));
  const AccessorView v = viewAccessor(ctx, accessorIndex, what);
  std::vector<uint32_t> out(v.count);
  for (size_t i = 0; i < v.count; ++i) {
    const uint8_t* e = v.element(i);
    uint32_t index = t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? load<uint8_t>(e)
                     : t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? load<uint16_t>(e)
                                                                   : load<uint32_t>(e);
    if (index >= vertexCount)
      ctx.fail(label(accessorIndex, what) + ": index " + std::to_string(index) + " at element " +
               std::to_string(i) + " is out of range (vertex count " + std::to_string(vertexCount) +
               ")");
    out[i] = index;
  }
  return out;
}

}  // namespace quartet::gltf
