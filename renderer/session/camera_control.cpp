#include "session/camera_control.h"

#include <algorithm>
#include <cmath>

namespace quartet {
namespace {

constexpr vec3 kWorldUp{0.f, 1.f, 0.f};

// forward, right, up from a view direction; right = forward × up as Camera expects.
Camera lookAlong(Camera c, vec3 forward) {
  c.forward = glm::normalize(forward);
  vec3 right = glm::cross(c.forward, kWorldUp);
  if (glm::length(right) < 1e-6f) right = c.right;  // looking straight up or down: keep right
  c.right = glm::normalize(right);
  c.up = glm::cross(c.right, c.forward);
  return c;
}

vec3 rotateAbout(vec3 v, vec3 axis, float angle) {
  // Rodrigues' rotation formula.
  const float cs = std::cos(angle), sn = std::sin(angle);
  return v * cs + glm::cross(axis, v) * sn + axis * glm::dot(axis, v) * (1.f - cs);
}

}  // namespace

CameraRig makeCameraRig(const Camera& camera, const Bounds3& sceneBounds) {
  const float size = sceneBounds.empty() ? 1.f : glm::length(sceneBounds.diagonal());
  const vec3 centre = sceneBounds.empty() ? camera.position + camera.forward : sceneBounds.center();
  const float along = std::max(glm::dot(centre - camera.position, camera.forward), 0.1f * size);
  return {camera, camera.position + camera.forward * along};
}

CameraRig orbitCamera(const CameraRig& rig, float yawRadians, float pitchRadians) {
  vec3 offset = rig.camera.position - rig.target;
  const float distance = glm::length(offset);
  if (!(distance > 0.f)) return rig;
  offset = rotateAbout(offset, kWorldUp, yawRadians);
  // Elevation of the offset above the horizon, kept within ±85°.
  const float elevation = std::asin(std::clamp(offset.y / distance, -1.f, 1.f));
  const float limit = 85.f * kPi / 180.f;
  const float pitch = std::clamp(elevation + pitchRadians, -limit, limit) - elevation;
  vec3 right = glm::cross(-offset, kWorldUp);
  if (glm::length(right) > 1e-6f) offset = rotateAbout(offset, glm::normalize(right), -pitch);
  CameraRig out = rig;
  out.camera.position = rig.target + offset;
  out.camera = lookAlong(out.camera, rig.target - out.camera.position);
  return out;
}

CameraRig panCamera(const CameraRig& rig, float dxFraction, float dyFraction) {
  const float distance = glm::length(rig.target - rig.camera.position);
  const float height = 2.f * distance * std::tan(0.5f * rig.camera.yfov);
  const vec3 shift = (-dxFraction * rig.camera.right + dyFraction * rig.camera.up) * height;
  CameraRig out = rig;
  out.camera.position += shift;
  out.target += shift;
  return out;
}

CameraRig dollyCamera(const CameraRig& rig, float factor) {
  if (!(factor > 0.f) || !std::isfinite(factor)) return rig;
  CameraRig out = rig;
  const vec3 offset = rig.camera.position - rig.target;
  const float distance = glm::length(offset);
  const float next = std::max(distance * factor, 1e-4f);
  out.camera.position = rig.target + offset * (next / std::max(distance, 1e-20f));
  return out;
}

}  // namespace quartet
