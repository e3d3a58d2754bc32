// Specular–diffuse–specular transport: a glass ball on a low plinth focuses a small area light
// into a caustic on the floor, and the camera sees that caustic only through a standing glass
// slab, so the caustic's pixels are L S D S E paths (light, ball, floor, slab, eye).
#include <cmath>
#include <numbers>

#include "scenes.h"

namespace quartet::assetgen {

GltfDocument causticGlass() {
  GltfDocument doc(
      "Caustic seen through glass: a glass ball on a plinth focuses a small light onto the "
      "floor; the camera views the caustic through a glass slab (L S D S E paths).");
  const int walls = doc.addMaterial(diffuseMaterial("walls", {0.5, 0.5, 0.5}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.7, 0.7, 0.7}));
  const int stone = doc.addMaterial(diffuseMaterial("plinth", {0.35, 0.3, 0.25}));
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.95, 0.85}, 150.0));

  const Box room = Box::fromMinMax({-2.5, 0.0, -2.5}, {2.5, 2.5, 2.5});
  MeshBuilder wallMesh, floorMesh;
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);

  // Ball lens of radius 0.2 resting 1 mm above a 0.12 m plinth. Its paraxial focus lies
  // n·R / (2(n − 1)) = 0.3 m from the centre for a distant light (0.37 m for this one, 1.6 m
  // away), just above the floor along the 45° beam, so the caustic is small and bright.
  constexpr double kRadius = 0.2, kPlinthHeight = 0.12;
  const dvec3 ball(0.0, kPlinthHeight + kRadius + 0.001, 0.0);
  MeshBuilder plinth, ballMesh;
  plinth.addBox(Box::fromMinMax({-0.06, 0.0, -0.06}, {0.06, kPlinthHeight, 0.06}), Facing::Outward);
  ballMesh.addUvSphere(ball, kRadius, 64, 32, Facing::Outward);

  // 0.2 m square light 1.6 m from the ball at 45° elevation on the −x side, facing the ball.
  const dvec3 toBall = glm::normalize(dvec3(1.0, -1.0, 0.0));
  const dvec3 lampCentre = ball - 1.6 * toBall;
  const dvec3 lampU(0.0, 0.0, 0.1);
  MeshBuilder lamp;
  lamp.addRect(lampCentre, lampU, glm::cross(toBall, lampU));

  CameraSpec camera;
  camera.position = {1.5, 0.85, 1.2};
  camera.target = {0.25, 0.05, 0.0};
  camera.yfov = 0.75;

  // The slab stands 0.6 m in front of the camera across its line of sight, turned 8° off square
  // so that it visibly shifts what lies behind it; 0.5 × 0.75 × 0.05 m, 1 mm off the floor.
  // Its top edge crosses the upper part of the view, so the ball and caustic are seen through
  // it and the far walls above it directly.
  const dvec3 view = glm::normalize(camera.target - camera.position);
  const dvec3 across = glm::normalize(dvec3(view.x, 0.0, view.z));
  const dvec3 slabFoot = camera.position + 0.6 * view;
  const double yaw = std::atan2(-across.z, across.x) + 8.0 * std::numbers::pi / 180.0;
  Box slab = Box::fromMinMax({-0.025, 0.001, -0.25}, {0.025, 0.751, 0.25})
                 .yawedAbout({0.0, 0.0, 0.0}, yaw);
  slab.centre += dvec3(slabFoot.x, 0.0, slabFoot.z);
  MeshBuilder slabMesh;
  slabMesh.addBox(slab, Facing::Outward);

  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("plinth", plinth, stone);
  doc.addMesh("glass-ball", ballMesh, glass);
  doc.addMesh("glass-slab", slabMesh, glass);
  doc.addMesh("light", lamp, light);
  doc.setCamera(camera);
  return doc;
}

}  // namespace quartet::assetgen
