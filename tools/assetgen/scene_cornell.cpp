// The Cornell box after the measured Cornell University data (box 0.556 × 0.5488 × 0.5592 m,
// camera 0.8 m in front of the open side, 39.3° field of view), in metres with +y up. The walls
// are axis-aligned here; the blocks keep the data's footprints and heights as exact boxes.
#include <numbers>

#include "scenes.h"

namespace quartet::assetgen {

namespace {

constexpr double kWidth = 0.556, kHeight = 0.5488, kDepth = 0.5592;
constexpr double kDegree = std::numbers::pi / 180.0;

// The walls (front face inward, the z = 0 side left open toward the camera) and the ceiling
// light, shared by both Cornell scenes.
void addCornellShell(GltfDocument& doc) {
  const int white = doc.addMaterial(diffuseMaterial("white", {0.73, 0.73, 0.73}));
  const int red = doc.addMaterial(diffuseMaterial("red", {0.63, 0.065, 0.05}));
  const int green = doc.addMaterial(diffuseMaterial("green", {0.14, 0.45, 0.09}));
  // Radiance (17, 13.6, 10.2) W·sr⁻¹·m⁻²: a warm light of the data's size.
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.8, 0.6}, 17.0));

  const Box room = Box::fromMinMax({0, 0, 0}, {kWidth, kHeight, kDepth});
  MeshBuilder whiteWalls, redWall, greenWall, lamp;
  whiteWalls.addBox(room, Facing::Inward, kFaceNegY | kFacePosY | kFacePosZ);
  redWall.addBox(room, Facing::Inward, kFacePosX);
  greenWall.addBox(room, Facing::Inward, kFaceNegX);
  // 0.13 × 0.105 m, 1 mm below the ceiling, front face down: cross(+x, +z) = −y.
  lamp.addRect({0.278, kHeight - 0.001, 0.2795}, {0.065, 0, 0}, {0, 0, 0.0525});
  doc.addMesh("floor-ceiling-back", whiteWalls, white);
  doc.addMesh("left-wall", redWall, red);
  doc.addMesh("right-wall", greenWall, green);
  doc.addMesh("ceiling-light", lamp, light);
}

// The data's own camera: 0.8 m in front of the open side, looking along +z; a 35 mm lens on a
// 25 mm film gives yfov = 2·atan(12.5/35).
void setCornellCamera(GltfDocument& doc) {
  CameraSpec camera;
  camera.position = {0.278, 0.273, -0.8};
  camera.target = {0.278, 0.273, 0.0};
  camera.yfov = 0.686046;
  doc.setCamera(camera);
}

}  // namespace

GltfDocument cornellBox() {
  GltfDocument doc(
      "Cornell box: diffuse walls (red left, green right), a tall and a short white block, a "
      "rectangular ceiling light; colour bleeding and soft shadows.");
  addCornellShell(doc);
  const int white = 0;  // the shell's first material
  // Footprint centres, sides and yaw fitted to the data's block corners.
  MeshBuilder tall, small;
  tall.addBox(Box::fromMinMax({0.3685 - 0.083, 0.0, 0.35125 - 0.083},
                              {0.3685 + 0.083, 0.33, 0.35125 + 0.083})
                  .yawedAbout({0.3685, 0, 0.35125}, 17.2 * kDegree),
              Facing::Outward);
  small.addBox(Box::fromMinMax({0.1855 - 0.0825, 0.0, 0.169 - 0.0825},
                               {0.1855 + 0.0825, 0.165, 0.169 + 0.0825})
                   .yawedAbout({0.1855, 0, 0.169}, -16.6 * kDegree),
               Facing::Outward);
  doc.addMesh("tall-block", tall, white);
  doc.addMesh("short-block", small, white);
  setCornellCamera(doc);
  return doc;
}

GltfDocument cornellSpheres() {
  GltfDocument doc(
      "Cornell box with a glass sphere (front right) and a mirror sphere (back left): caustics "
      "on the floor from the glass sphere, mirror reflections of the box.");
  addCornellShell(doc);
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int mirror = doc.addMaterial(mirrorMaterial("mirror", {0.95, 0.95, 0.95}));
  // Radius 0.1 m, lifted 1 mm off the floor so no sphere vertex lies in the floor plane.
  MeshBuilder glassSphere, mirrorSphere;
  glassSphere.addUvSphere({0.17, 0.101, 0.17}, 0.1, 48, 24, Facing::Outward);
  mirrorSphere.addUvSphere({0.385, 0.101, 0.37}, 0.1, 48, 24, Facing::Outward);
  doc.addMesh("glass-sphere", glassSphere, glass);
  doc.addMesh("mirror-sphere", mirrorSphere, mirror);
  setCornellCamera(doc);
  return doc;
}

}  // namespace quartet::assetgen
