#pragma once
// The hard scenes (assets/hard, assets/README.md): small scenes built to break
// renderers numerically. Each builder's comment says what the scene stresses.
#include "gltf_writer.h"

namespace quartet::assetgen {

GltfDocument doorNearlyClosed();
GltfDocument keyhole();
GltfDocument sealedLight();
GltfDocument thinWalledBox();
GltfDocument glassMirrorRoom();
GltfDocument tinyBrightLight();
GltfDocument lightInGlassSphere();
GltfDocument tirTrap();
GltfDocument specularDiffuseSpecular();
GltfDocument cameraInsideObject();
GltfDocument iorOneFurnace();
GltfDocument furnaceSpheres();
GltfDocument degenerateGeometry();
// The same small room at `scale` times its size (every position and the camera's znear).
GltfDocument scaledRoom(double scale);

}  // namespace quartet::assetgen
