// Hard scenes (assets/hard): the door-ajar rooms with the opening almost shut, so that almost
// no light path reaches anything the camera sees.
#include "door_rooms.h"
#include "hard_scenes.h"

namespace quartet::assetgen {

// Stresses: a visible fraction of uniform light paths below 1e-4 (assets/README.md records the
// measured value). The chains must find and keep the rare visible paths, b_1 must stay a
// positive finite estimate of that tiny fraction, and uniform SPPM must not divide by it.
GltfDocument doorNearlyClosed() {
  DoorRoomsSpec spec;
  spec.description =
      "Door nearly closed: the door-ajar rooms with the door opened 0.1 degrees (a 1.6 mm gap at "
      "the latch); almost no light path from the far room reaches what the camera sees.";
  spec.doorAngleDegrees = 0.1;
  return doorRooms(spec);
}

// Stresses: the only opening is a 1.5 × 3 cm keyhole through a closed door; light reaches the
// near room through it directly (a small spot) or after diffuse bounces, both rarer still than
// through the nearly closed door.
GltfDocument keyhole() {
  DoorRoomsSpec spec;
  spec.description =
      "Keyhole: the door-ajar rooms with the door closed; a 1.5 x 3 cm keyhole through it is the "
      "only way for light to reach the near room the camera sees.";
  spec.doorAngleDegrees = 0.0;
  spec.keyhole = true;
  return doorRooms(spec);
}

}  // namespace quartet::assetgen
