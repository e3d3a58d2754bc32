#include "session/camera_control.h"

#include <gtest/gtest.h>

namespace quartet {
namespace {

CameraRig testRig() {
  Camera c;
  c.position = vec3(0.f, 1.f, 5.f);
  Bounds3 b;
  b.extend(vec3(-1.f, 0.f, -1.f));
  b.extend(vec3(1.f, 2.f, 1.f));
  return makeCameraRig(c, b);
}

void expectOrthonormal(const Camera& c) {
  EXPECT_NEAR(glm::length(c.forward), 1.f, 1e-5f);
  EXPECT_NEAR(glm::length(c.right), 1.f, 1e-5f);
  EXPECT_NEAR(glm::length(c.up), 1.f, 1e-5f);
  EXPECT_NEAR(glm::dot(c.forward, c.right), 0.f, 1e-5f);
  EXPECT_NEAR(glm::dot(c.forward, c.up), 0.f, 1e-5f);
  // right = forward × up, the Camera convention (−z forward, +x right, +y up).
  EXPECT_NEAR(glm::length(glm::cross(c.forward, c.up) - c.right), 0.f, 1e-5f);
}

TEST(CameraControl, PivotIsTheSceneCentreSeenAlongTheAxis) {
  const CameraRig rig = testRig();
  EXPECT_NEAR(rig.target.x, 0.f, 1e-6f);
  EXPECT_NEAR(rig.target.y, 1.f, 1e-6f);
  EXPECT_NEAR(rig.target.z, 0.f, 1e-6f);
}

TEST(CameraControl, OrbitKeepsDistanceAndLooksAtThePivot) {
  const CameraRig rig = testRig();
  const CameraRig turned = orbitCamera(rig, 0.5f * kPi, 0.3f);
  EXPECT_NEAR(glm::length(turned.camera.position - turned.target), 5.f, 1e-4f);
  const vec3 toPivot = glm::normalize(turned.target - turned.camera.position);
  EXPECT_NEAR(glm::dot(toPivot, turned.camera.forward), 1.f, 1e-5f);
  expectOrthonormal(turned.camera);
  // A quarter turn of yaw from +z puts the camera on the ±x side.
  EXPECT_GT(std::abs(turned.camera.position.x), 3.f);
}

TEST(CameraControl, PitchStopsShortOfThePole) {
  CameraRig rig = testRig();
  for (int i = 0; i < 20; ++i) rig = orbitCamera(rig, 0.f, 0.5f);
  const vec3 offset = glm::normalize(rig.camera.position - rig.target);
  EXPECT_LT(std::abs(offset.y), std::sin(86.f * kPi / 180.f));
  expectOrthonormal(rig.camera);
}

TEST(CameraControl, PanMovesCameraAndPivotTogether) {
  const CameraRig rig = testRig();
  const CameraRig moved = panCamera(rig, 0.25f, 0.f);
  const vec3 shift = moved.camera.position - rig.camera.position;
  EXPECT_NEAR(glm::length(shift - (moved.target - rig.target)), 0.f, 1e-5f);
  EXPECT_NEAR(glm::dot(shift, rig.camera.forward), 0.f, 1e-5f);
  // Dragging right moves the scene right, so the camera moves left.
  EXPECT_LT(glm::dot(shift, rig.camera.right), 0.f);
}

TEST(CameraControl, DollyScalesTheDistance) {
  const CameraRig rig = testRig();
  EXPECT_NEAR(glm::length(dollyCamera(rig, 0.5f).camera.position - rig.target), 2.5f, 1e-5f);
  EXPECT_NEAR(glm::length(dollyCamera(rig, -1.f).camera.position - rig.target), 5.f,
              1e-5f);  // refused
}

}  // namespace
}  // namespace quartet
