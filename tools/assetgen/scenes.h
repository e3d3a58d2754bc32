#pragma once
// The shipped scenes (assets/README.md describes each). Every builder is a pure function of its
// parameters, so regenerating gives byte-identical files.
#include "gltf_writer.h"

namespace quartet::assetgen {

GltfDocument cornellBox();
GltfDocument cornellSpheres();
GltfDocument doorAjar();
GltfDocument causticGlass();

// A closed inward-facing diffuse emitting sphere: radiance inside is emission / (1 − albedo).
struct FurnaceParams {
  double albedo = 0.5;
  double emission = 1.0;
};
GltfDocument furnace(const FurnaceParams& params);

}  // namespace quartet::assetgen
