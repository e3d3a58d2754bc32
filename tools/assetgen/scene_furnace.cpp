// The furnace test: inside a closed enclosure whose walls all have diffuse albedo ρ and emit
// Le, the rendering equation L = Le + ρ·L has the constant solution L = Le / (1 − ρ) at every
// point and direction, whatever the shape; a sphere keeps the geometry simple.
#include <stdexcept>

#include "scenes.h"

namespace quartet::assetgen {

GltfDocument furnace(const FurnaceParams& params) {
  if (!(params.albedo >= 0.0 && params.albedo < 1.0))
    throw std::invalid_argument("furnace albedo must lie in [0, 1)");
  if (!(params.emission >= 0.0)) throw std::invalid_argument("furnace emission must be >= 0");
  GltfDocument doc(
      "Furnace: closed inward-facing diffuse emitting sphere; radiance is Le / (1 - albedo) "
      "everywhere inside.");
  MaterialSpec wall = diffuseMaterial("furnace-wall", glm::dvec3(params.albedo));
  if (params.emission > 0.0) {
    wall.emissiveFactor = glm::dvec3(1.0);
    wall.emissiveStrength = params.emission;
  }
  const int material = doc.addMaterial(wall);
  MeshBuilder sphere;
  sphere.addUvSphere({0, 0, 0}, 1.0, 64, 32, Facing::Inward);
  doc.addMesh("furnace-sphere", sphere, material);

  CameraSpec camera;
  camera.position = {0.0, 0.0, 0.0};
  camera.target = {0.0, 0.0, -1.0};
  camera.yfov = 1.0;
  doc.setCamera(camera);
  doc.setExtra("albedo", params.albedo);
  doc.setExtra("emission", params.emission);
  doc.setExtra("expectedRadiance", params.emission / (1.0 - params.albedo));
  return doc;
}

}  // namespace quartet::assetgen
