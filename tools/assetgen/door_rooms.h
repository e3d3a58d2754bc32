#pragma once
// The two-room door scene (scene_door_ajar.cpp) with its door as a parameter, shared by
// door-ajar and the hard variants door-nearly-closed and keyhole.
#include <string>

#include "gltf_writer.h"

namespace quartet::assetgen {

struct DoorRoomsSpec {
  std::string description;
  // How far the door is swung into the far room about its hinge, in degrees. 0 closes it: it
  // then sits 5 mm into the wall's far face so that no door face is coplanar with a wall face.
  double doorAngleDegrees = 3.0;
  // A keyhole through the door (only meaningful with the door closed): 1.5 × 3 cm, centred
  // 1.0 m above the floor and 0.17 m in from the latch edge.
  bool keyhole = false;
};

GltfDocument doorRooms(const DoorRoomsSpec& spec);

}  // namespace quartet::assetgen
