#pragma once
// Mouse camera moves of the viewer (orbit, pan, dolly) as pure functions on a Camera and the
// point it turns about. World up is +y, the glTF convention.
#include "scene/camera.h"
#include "scene/scene.h"

namespace quartet {

struct CameraRig {
  Camera camera;
  vec3 target{0.f};  // the orbit pivot, on the camera's forward axis
};

// The pivot for a loaded camera: the point on its forward axis nearest the scene's centre,
// at least a tenth of the scene's size in front of it.
CameraRig makeCameraRig(const Camera& camera, const Bounds3& sceneBounds);

// Turns the camera about the pivot: yaw about world up, pitch about the camera's right axis,
// the pitch kept short of the poles so the basis never flips.
CameraRig orbitCamera(const CameraRig& rig, float yawRadians, float pitchRadians);
// Moves camera and pivot in the image plane by fractions of the image height at the pivot's
// distance (a drag of the full image height moves the pivot across the view).
CameraRig panCamera(const CameraRig& rig, float dxFraction, float dyFraction);
// Moves the camera towards the pivot: distance × factor (factor > 0), never through the pivot.
CameraRig dollyCamera(const CameraRig& rig, float factor);

}  // namespace quartet
