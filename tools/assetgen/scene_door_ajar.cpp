// Two rooms joined by a wall whose door stands a few degrees ajar, after the door scene of Veach
// and Guibas, "Metropolis Light Transport" (SIGGRAPH 1997): the light hangs in the far room, out of
// the camera's sight, and reaches the visible near room only through the wedge-shaped gap between
// the door and the wall.
#include <numbers>

#include "door_rooms.h"
#include "scenes.h"

namespace quartet::assetgen {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kRoomHalfWidth = 2.0, kCeiling = 2.6;
constexpr double kFarEnd = -3.1, kNearEnd = 4.0;    // z of the end walls
constexpr double kWallNear = 0.0, kWallFar = -0.1;  // the dividing wall's two faces
constexpr double kOpeningLeft = 0.3, kOpeningRight = 1.2, kOpeningTop = 2.0;
// Overlap of touching solids: the dividing wall reaches 1 cm into the shell and the lintel 1 cm
// into the jambs, so no crack or coplanar pair exists where they meet.
constexpr double kOverlap = 0.01;

}  // namespace

GltfDocument doorRooms(const DoorRoomsSpec& spec) {
  GltfDocument doc(spec.description);
  const int wall = doc.addMaterial(diffuseMaterial("wall", {0.75, 0.75, 0.75}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.55, 0.5, 0.45}));
  const int wood = doc.addMaterial(diffuseMaterial("door", {0.6, 0.42, 0.28}));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.92, 0.8}, 2000.0));

  // One inward-facing shell around both rooms; the dividing wall splits it in two.
  const Box shell =
      Box::fromMinMax({-kRoomHalfWidth, 0.0, kFarEnd}, {kRoomHalfWidth, kCeiling, kNearEnd});
  MeshBuilder walls, floorMesh;
  walls.addBox(shell, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(shell, Facing::Inward, kFaceNegY);

  // The dividing wall as three solid boxes (front faces outward) around the door opening.
  const double outside = kRoomHalfWidth + kOverlap;
  walls.addBox(Box::fromMinMax({-outside, -kOverlap, kWallFar},
                               {kOpeningLeft, kCeiling + kOverlap, kWallNear}),
               Facing::Outward);
  walls.addBox(Box::fromMinMax({kOpeningRight, -kOverlap, kWallFar},
                               {outside, kCeiling + kOverlap, kWallNear}),
               Facing::Outward);
  walls.addBox(Box::fromMinMax({kOpeningLeft - kOverlap, kOpeningTop, kWallFar},
                               {kOpeningRight + kOverlap, kCeiling + kOverlap, kWallNear}),
               Facing::Outward);

  // The door hangs on the far side of the wall, overlapping the opening by 2 cm on each side and
  // at the top, hinged on its near-face edge at x = 1.22 and swung 3° into the far room: the
  // latch edge stands 0.92·sin 3° ≈ 4.8 cm off the wall at the jamb. Its foot sinks 5 mm into
  // the floor so no gap opens beneath it.
  const double doorLeft = kOpeningLeft - 0.02, doorRight = kOpeningRight + 0.02;
  constexpr double kDoorFoot = -0.005, kDoorTop = kOpeningTop + 0.02, kDoorThickness = 0.04;
  MeshBuilder door;
  if (spec.doorAngleDegrees != 0.0) {
    const Box closedDoor = Box::fromMinMax({doorLeft, kDoorFoot, kWallFar - kDoorThickness},
                                           {doorRight, kDoorTop, kWallFar});
    door.addBox(closedDoor.yawedAbout({doorRight, 0.0, kWallFar}, -spec.doorAngleDegrees * kDegree),
                Facing::Outward);
  } else {
    // Closed: 5 mm into the wall, so the door's near face crosses the jambs instead of lying on
    // the wall's far face.
    const double zNear = kWallFar + 0.005, zFar = zNear - kDoorThickness;
    if (!spec.keyhole) {
      door.addBox(Box::fromMinMax({doorLeft, kDoorFoot, zFar}, {doorRight, kDoorTop, zNear}),
                  Facing::Outward);
    } else {
      // Four solid boxes around the hole; the pieces above and below it reach into the side
      // pieces by kOverlap, like the wall's lintel.
      const double holeLeft = doorLeft + 0.17, holeRight = holeLeft + 0.015;
      const double holeBottom = 1.0 - 0.015, holeTop = 1.0 + 0.015;
      door.addBox(Box::fromMinMax({doorLeft, kDoorFoot, zFar}, {holeLeft, kDoorTop, zNear}),
                  Facing::Outward);
      door.addBox(Box::fromMinMax({holeRight, kDoorFoot, zFar}, {doorRight, kDoorTop, zNear}),
                  Facing::Outward);
      door.addBox(Box::fromMinMax({holeLeft - kOverlap, kDoorFoot, zFar},
                                  {holeRight + kOverlap, holeBottom, zNear}),
                  Facing::Outward);
      door.addBox(Box::fromMinMax({holeLeft - kOverlap, holeTop, zFar},
                                  {holeRight + kOverlap, kDoorTop, zNear}),
                  Facing::Outward);
    }
  }

  // A 0.6 m square ceiling panel in the far room, facing down (cross(+x, +z) = −y), on the
  // latch side of the door so that some of its light passes the gap directly.
  MeshBuilder lamp;
  lamp.addRect({-0.7, kCeiling - 0.01, -1.0}, {0.3, 0, 0}, {0, 0, 0.3});

  doc.addMesh("walls", walls, wall);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("door", door, wood);
  doc.addMesh("far-room-light", lamp, light);

  CameraSpec camera;
  camera.position = {-1.3, 1.45, 3.6};
  camera.target = {0.45, 0.75, -0.1};
  camera.yfov = 0.96;
  doc.setCamera(camera);
  return doc;
}

GltfDocument doorAjar() {
  DoorRoomsSpec spec;
  spec.description =
      "Door ajar: two closed rooms joined by a door opened 3 degrees; the only light is in the "
      "far room, and the near room the camera sees is lit through the gap (mostly multi-bounce "
      "diffuse paths through a narrow opening).";
  spec.doorAngleDegrees = 3.0;
  return doorRooms(spec);
}

}  // namespace quartet::assetgen
