#pragma once
// Triangle meshes for the generated scenes, built in world space (metres, +y up) in double
// precision and stored as float32. Every primitive shares exact corner/vertex values between the
// faces that meet, so closed shapes stay watertight after the float conversion.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace quartet::assetgen {

using glm::dvec3;

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;

  size_t triangleCount() const { return indices.size() / 3; }
};

// Which side of a closed shape its front faces (glTF winding, cross(p1−p0, p2−p0)) look at.
enum class Facing : uint8_t { Outward, Inward };

// Faces of a box, named by their outward normal in the box's own frame.
enum BoxFace : uint8_t {
  kFacePosX = 1 << 0,
  kFaceNegX = 1 << 1,
  kFacePosY = 1 << 2,
  kFaceNegY = 1 << 3,
  kFacePosZ = 1 << 4,
  kFaceNegZ = 1 << 5,
  kAllFaces = 0x3f,
};

// An oriented box: centre, orthonormal right-handed axes, half extents along them.
struct Box {
  dvec3 centre{0.0};
  dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  dvec3 halfExtents{0.5};

  static Box fromMinMax(dvec3 lo, dvec3 hi);
  // A box turned by `angle` radians about the vertical line through `pivot` (right-handed about
  // +y, so a positive angle takes +x toward −z).
  Box yawedAbout(dvec3 pivot, double angle) const;
};

class MeshBuilder {
 public:
  // Every position (not normal) is multiplied by `scale`, so one builder function can write the
  // same scene at several sizes (the hard scale variants).
  explicit MeshBuilder(double scale = 1.0) : scale_(scale) {}

  // The planar quad p0 p1 p2 p3, counter-clockwise seen from its front face.
  void addQuad(dvec3 p0, dvec3 p1, dvec3 p2, dvec3 p3);
  // The rectangle centre ± u ± v; its front face looks along cross(u, v).
  void addRect(dvec3 centre, dvec3 u, dvec3 v);
  void addBox(const Box& box, Facing facing, uint8_t faces = kAllFaces);
  // UV sphere with smooth normals: `segments` around +y, `rings` from pole to pole.
  void addUvSphere(dvec3 centre, double radius, int segments, int rings, Facing facing);

  // Raw vertices and index triples, for geometry no primitive above makes (the degenerate
  // hard scene: NaN or zero normals, repeated indices, reversed winding).
  uint32_t addVertex(dvec3 p, dvec3 n, glm::dvec2 uv);
  void addTriangle(uint32_t a, uint32_t b, uint32_t c);

  const MeshData& data() const { return mesh_; }

 private:
  double scale_;
  MeshData mesh_;
};

}  // namespace quartet::assetgen
