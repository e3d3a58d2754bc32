// Hard scenes (assets/hard) about geometry: malformed-but-loadable triangles and normals, and
// one room at very different scales.
#include <limits>

#include "hard_scenes.h"

namespace quartet::assetgen {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// Stresses: every kind of bad triangle a real exporter writes, in one view. Zero-area triangles
// (collinear corners, a repeated index) must be dropped; slivers 1e-4 and 1e-7 m wide must not
// give NaN normals or frames; a quad whose two triangles share no vertex and a triangle stored
// twice (coplanar duplicates) must not leak; zero, NaN and infinite vertex normals must be
// repaired (the loader warns); a quad wound against its stored normals must stay consistent;
// and one triangle reaching to x = 1e7 stretches the scene bounds far past the room.
GltfDocument degenerateGeometry() {
  GltfDocument doc(
      "Degenerate geometry: zero-area and sliver triangles, duplicated vertices and faces, zero, "
      "NaN and infinite normals, reversed winding and a vertex at 1e7, in a lit room.");
  const int walls = doc.addMaterial(diffuseMaterial("walls", {0.6, 0.6, 0.6}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.5, 0.5, 0.5}));
  const int junkMaterial = doc.addMaterial(diffuseMaterial("junk", {0.7, 0.6, 0.4}));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.95, 0.85}, 10.0));
  const Box room = Box::fromMinMax({-1.5, 0.0, -1.5}, {1.5, 2.5, 1.5});
  MeshBuilder wallMesh, floorMesh, lamp;
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);
  lamp.addRect({0.0, 2.49, 0.0}, {0.25, 0, 0}, {0, 0, 0.25});

  MeshBuilder junk;
  const dvec3 toCamera(0, 0, 1);
  auto vertex = [&](dvec3 p, dvec3 n = {0, 0, 1}) { return junk.addVertex(p, n, {0, 0}); };
  auto triangle = [&](dvec3 a, dvec3 b, dvec3 c, dvec3 n = {0, 0, 1}) {
    junk.addTriangle(vertex(a, n), vertex(b, n), vertex(c, n));
  };
  // Zero area: three collinear corners (exact in float, so the cross product is exactly 0),
  // and a triangle naming one vertex twice.
  triangle({-1.25, 0.25, -0.5}, {-1.0, 0.5, -0.5}, {-0.75, 0.75, -0.5});
  const uint32_t a = vertex({-1.2, 0.8, -0.5}), b = vertex({-0.8, 0.8, -0.5});
  junk.addTriangle(a, a, b);
  // Slivers 1 m long and 1e-4 m, 1e-7 m wide, standing on the floor.
  triangle({-0.9, 0.0, -0.8}, {-0.9 + 1e-4, 0.0, -0.8}, {-0.9, 1.0, -0.8});
  triangle({-0.8, 0.0, -0.8}, {-0.8 + 1e-7, 0.0, -0.8}, {-0.8, 1.0, -0.8});
  // Duplicated vertices: a quad whose two triangles have their own copies of the shared corners,
  // and one triangle stored twice.
  triangle({-0.6, 0.1, -0.7}, {-0.2, 0.1, -0.7}, {-0.2, 0.5, -0.7});
  triangle({-0.6, 0.1, -0.7}, {-0.2, 0.5, -0.7}, {-0.6, 0.5, -0.7});
  for (int copy = 0; copy < 2; ++copy)
    triangle({-0.6, 0.6, -0.7}, {-0.2, 0.6, -0.7}, {-0.4, 0.9, -0.7});
  // Zero normals on a quad; NaN and infinite normals on another.
  const dvec3 zero(0.0), nan(kNaN, kNaN, kNaN), inf(0.0, kInf, 0.0);
  const uint32_t z0 = vertex({0.0, 0.1, -0.7}, zero), z1 = vertex({0.4, 0.1, -0.7}, zero);
  const uint32_t z2 = vertex({0.4, 0.5, -0.7}, zero), z3 = vertex({0.0, 0.5, -0.7}, zero);
  junk.addTriangle(z0, z1, z2);
  junk.addTriangle(z0, z2, z3);
  const uint32_t n0 = vertex({0.0, 0.6, -0.7}, nan), n1 = vertex({0.4, 0.6, -0.7}, toCamera);
  const uint32_t n2 = vertex({0.4, 1.0, -0.7}, inf), n3 = vertex({0.0, 1.0, -0.7}, nan);
  junk.addTriangle(n0, n1, n2);
  junk.addTriangle(n0, n2, n3);
  // Reversed winding: the front face (cross(p1 − p0, p2 − p0)) looks away from the camera, the
  // stored normals towards it.
  triangle({0.6, 0.1, -0.7}, {1.0, 0.5, -0.7}, {1.0, 0.1, -0.7}, toCamera);
  triangle({0.6, 0.1, -0.7}, {0.6, 0.5, -0.7}, {1.0, 0.5, -0.7}, toCamera);
  // A triangle from the middle of the room out through the +x wall to x = 1e7.
  triangle({0.6, 0.8, -0.6}, {1e7, 0.9, -0.6}, {0.6, 1.0, -0.6}, toCamera);

  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("junk", junk, junkMaterial);
  doc.addMesh("light", lamp, light);

  CameraSpec camera;
  camera.position = {0.0, 0.9, 1.2};
  camera.target = {0.0, 0.55, -0.7};
  camera.yfov = 1.0;
  doc.setCamera(camera);
  return doc;
}

// Stresses: scale. A closed 1 m room with a 2 mm thin panel and a glass ball, written at 1e-3
// and 1e5 times its size. Radiance does not depend on scale, so both must render the same image:
// ray offsets, shadow epsilons, SPPM radii, hash-grid cells and light pdfs (1/area) must all be
// relative, and at 1e-3 the panel is 2 µm thick, at 1e5 the coordinates' float spacing is 8 mm.
GltfDocument scaledRoom(double scale) {
  GltfDocument doc(
      "Scaled room: a closed 1 m room with a light, a 2 mm thin panel and a glass ball, at " +
      std::string(scale < 1.0 ? "1e-3" : "1e5") +
      " times that size; radiance does not depend on scale, so every scale gives the same image.");
  const int walls = doc.addMaterial(diffuseMaterial("walls", {0.7, 0.7, 0.7}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.5, 0.5, 0.5}));
  const int panel = doc.addMaterial(diffuseMaterial("panel", {0.6, 0.3, 0.2}));
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.9, 0.8}, 15.0));
  const Box room = Box::fromMinMax({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  MeshBuilder wallMesh(scale), floorMesh(scale), panelMesh(scale), ball(scale), lamp(scale);
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);
  panelMesh.addBox(Box::fromMinMax({0.2, 0.0, 0.5}, {0.6, 0.6, 0.502}), Facing::Outward);
  ball.addUvSphere({0.72, 0.121, 0.3}, 0.12, 16, 8, Facing::Outward);
  lamp.addRect({0.5, 0.999, 0.5}, {0.1, 0, 0}, {0, 0, 0.1});
  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("panel", panelMesh, panel);
  doc.addMesh("glass-ball", ball, glass);
  doc.addMesh("light", lamp, light);

  CameraSpec camera;
  camera.position = scale * dvec3(0.5, 0.55, 0.95);
  camera.target = scale * dvec3(0.5, 0.35, 0.0);
  camera.yfov = 1.1;
  camera.znear = 0.01 * scale;
  doc.setCamera(camera);
  doc.setExtra("scale", scale);
  return doc;
}

}  // namespace quartet::assetgen
