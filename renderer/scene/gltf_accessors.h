#pragma once
// Typed, bounds-checked reads of glTF accessors. Every accessor is validated against its
// bufferView and buffer before anything is allocated, so a count of 1e12 in a 100-byte file is
// an error instead of a terabyte allocation.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "math/vec.h"
#include "scene/gltf_context.h"

namespace quartet::gltf {

// A validated accessor: element i starts at data + i·stride and holds `components` values of
// `componentType`, all inside the buffer.
struct AccessorView {
  const uint8_t* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
  int componentType = 0;
  int components = 0;
  bool normalized = false;
  const uint8_t* element(size_t i) const { return data + i * stride; }
};

// `what` names the use in messages, e.g. "mesh 0 'Cube' primitive 1 POSITION".
AccessorView viewAccessor(const Context& ctx, int accessorIndex, const std::string& what);

inline constexpr const char* kMeshQuantization = "KHR_mesh_quantization";

// POSITION: FLOAT VEC3 (glTF 2.0 §3.7.2.1), or with KHR_mesh_quantization any 8- or 16-bit
// integer, normalized or not. Non-finite values are an error.
std::vector<vec3> readFloatVec3(const Context& ctx, int accessorIndex, const std::string& what);
// NORMAL: FLOAT VEC3, or with KHR_mesh_quantization normalized BYTE / SHORT; NaN and infinite
// values are returned as they are: a bad normal says nothing about where the surface is, so the
// geometry code repairs it per vertex (gltf_geometry.cpp) instead of refusing the file.
std::vector<vec3> readNormals(const Context& ctx, int accessorIndex, const std::string& what);
// TEXCOORD_n: FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT, VEC2; with
// KHR_mesh_quantization any 8- or 16-bit integer, normalized or not.
std::vector<vec2> readTexcoords(const Context& ctx, int accessorIndex, const std::string& what);
// COLOR_0: FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT, VEC3 or VEC4 (alpha dropped);
// linear RGB clamped to [0, 1].
std::vector<vec3> readColors(const Context& ctx, int accessorIndex, const std::string& what);
// EXT_mesh_gpu_instancing ROTATION: VEC4 unit quaternions (x, y, z, w), FLOAT or normalized BYTE /
// SHORT; non-finite values and zero quaternions are an error, others are normalised.
std::vector<glm::dquat> readRotations(const Context& ctx, int accessorIndex,
                                      const std::string& what);
// Indices: SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT, each < vertexCount.
std::vector<uint32_t> readIndices(const Context& ctx, int accessorIndex, size_t vertexCount,
                                  const std::string& what);

}  // namespace quartet::gltf
