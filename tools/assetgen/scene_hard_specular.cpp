// Hard scenes (assets/hard) about delta surfaces: specular chains on both sides of a diffuse
// vertex, a camera that starts inside glass, and glass that should not be there at all.
#include <cmath>
#include <numbers>

#include "hard_scenes.h"

namespace quartet::assetgen {

// Stresses: L S D S E paths with mirrors. A 5 cm light faces a mirror tilted 45° that throws
// its reflection onto the floor as a bright patch (L S D); the camera sees nothing but a second
// mirror (every camera path starts E S), in which that patch appears. Next-event estimation
// cannot reach the light through the first mirror, so the patch comes from photons only.
GltfDocument specularDiffuseSpecular() {
  GltfDocument doc(
      "Specular-diffuse-specular: a small light reflected by a 45-degree mirror onto the floor, "
      "seen by the camera only in a second mirror (L S D S E paths).");
  const int walls = doc.addMaterial(diffuseMaterial("walls", {0.5, 0.5, 0.5}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.7, 0.7, 0.7}));
  const int mirror = doc.addMaterial(mirrorMaterial("mirror", {0.95, 0.95, 0.95}));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 1.0, 1.0}, 2000.0));
  const Box room = Box::fromMinMax({-2.0, 0.0, -2.0}, {2.0, 2.5, 2.0});
  MeshBuilder wallMesh, floorMesh, mirrors, lamp;
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);
  // The light at x = −1.9 faces +x: cross(+y, +z) = +x.
  lamp.addRect({-1.9, 1.0, 0.0}, {0, 0.025, 0}, {0, 0, 0.025});
  // First mirror, 0.5 m square at x = −1.4, normal (−1, −1, 0)/√2: light travelling +x leaves
  // it straight down, onto the floor around x = −1.4.
  const double h = 0.25 / std::sqrt(2.0);
  mirrors.addRect({-1.4, 1.0, 0.0}, {h, -h, 0}, {0, 0, 0.25});
  // Second mirror, 1.5 m square on the +x wall (1 cm off it), facing −x: the camera looks into it.
  mirrors.addRect({1.99, 1.0, 0.0}, {0, 0, 0.75}, {0, 0.75, 0});
  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("mirrors", mirrors, mirror);
  doc.addMesh("light", lamp, light);

  CameraSpec camera;
  camera.position = {0.5, 1.3, 0.0};
  camera.target = {1.99, 0.9, 0.0};
  camera.yfov = 0.7;
  doc.setCamera(camera);
  return doc;
}

// Stresses: the camera starts inside a solid glass cube (IOR 1.5) and looks out at a lit room.
// Its first hit is the inside of a dielectric (a back face): the relative IOR flips, rays beyond
// the critical angle reflect back inside, and the ray differentials refract the other way.
GltfDocument cameraInsideObject() {
  GltfDocument doc(
      "Camera inside an object: the camera sits inside a solid glass cube (IOR 1.5) in a lit "
      "room and sees the room through the cube's faces.");
  const int walls = doc.addMaterial(diffuseMaterial("walls", {0.6, 0.6, 0.6}));
  const int floor = doc.addMaterial(diffuseMaterial("floor", {0.5, 0.45, 0.4}));
  const int block = doc.addMaterial(diffuseMaterial("block", {0.2, 0.4, 0.7}));
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int light = doc.addMaterial(emitterMaterial("light", {1.0, 0.95, 0.85}, 10.0));
  const Box room = Box::fromMinMax({-1.5, 0.0, -1.5}, {1.5, 2.5, 1.5});
  MeshBuilder wallMesh, floorMesh, blockMesh, cube, lamp;
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);
  blockMesh.addBox(Box::fromMinMax({0.2, 0.0, -1.0}, {0.7, 0.6, -0.5}), Facing::Outward);
  cube.addBox(Box::fromMinMax({-0.25, 0.95, -0.25}, {0.25, 1.45, 0.25}), Facing::Outward);
  lamp.addRect({0.0, 2.49, 0.0}, {0.25, 0, 0}, {0, 0, 0.25});
  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
  doc.addMesh("block", blockMesh, block);
  doc.addMesh("glass-cube", cube, glass);
  doc.addMesh("light", lamp, light);

  CameraSpec camera;
  camera.position = {0.0, 1.2, 0.1};
  camera.target = {0.3, 0.6, -1.0};
  camera.yfov = 1.0;
  doc.setCamera(camera);
  return doc;
}

namespace {

// The furnace box of the hard furnaces: a closed inward 2 m cube whose walls have albedo 0.5 and
// emit 1, so every surface of the same material has radiance exactly 2; returns that material.
int addFurnaceBox(GltfDocument& doc) {
  MaterialSpec wall = diffuseMaterial("furnace-wall", glm::dvec3(0.5));
  wall.emissiveFactor = glm::dvec3(1.0);
  wall.emissiveStrength = 1.0;
  const int material = doc.addMaterial(wall);
  MeshBuilder box;
  box.addBox(Box::fromMinMax({-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}), Facing::Inward);
  doc.addMesh("furnace-box", box, material);
  doc.setExtra("albedo", 0.5);
  doc.setExtra("emission", 1.0);
  doc.setExtra("expectedRadiance", 2.0);
  return material;
}

}  // namespace

// Stresses: glass with IOR 1.0 (η_rel = 1: Fresnel reflectance 0, no bending, 1/η² = 1) inside
// a furnace. The closed box's walls all have albedo 0.5 and emit 1, so the radiance is exactly
// Le/(1 − ρ) = 2 everywhere, and an IOR-1 cube is invisible: any energy it gains or loses, or any
// NaN from a 0/0 at η = 1, shows as a pixel away from 2. The cube is flat-shaded and turned 30°
// so the camera sees three faces at different angles; a smooth-shaded sphere would not do here,
// because where its interpolated normals disagree with the facets near the silhouette the hit is
// black by the leak rule (bsdf_world.h), which is no property of IOR 1. The analytic answer also
// serves the long-run convergence test.
GltfDocument iorOneFurnace() {
  GltfDocument doc(
      "IOR-one glass in a furnace: a glass cube of IOR 1.0 inside a closed box whose walls have "
      "albedo 0.5 and emit 1; the exact radiance is 2 everywhere and the cube is invisible.");
  addFurnaceBox(doc);
  const int glass = doc.addMaterial(glassMaterial("ior-one-glass", 1.0));
  MeshBuilder cube;
  const dvec3 centre(0.0, -0.25, -0.3);
  cube.addBox(Box::fromMinMax(centre - 0.3, centre + 0.3)
                  .yawedAbout(centre, 30.0 * std::numbers::pi / 180.0),
              Facing::Outward);
  doc.addMesh("ior-one-cube", cube, glass);
  doc.setCamera({.position = {0.0, 0.0, 0.8}, .target = {0.0, -0.1, -1.0}, .yfov = 1.0});
  return doc;
}

// Stresses: a kernel that keeps photons on flat and on curved surfaces alike. The
// furnace box (albedo 0.5, Le = 1) holds two smooth-shaded diffuse spheres with the same
// material, one large (R = 0.35 m) and one small (R = 0.08 m, below the SPPM radius at small
// image sizes); the exact radiance is 2 on every surface, flat, convex or concave corner.
GltfDocument furnaceSpheres() {
  GltfDocument doc(
      "Furnace with spheres: a closed box whose walls and two smooth diffuse spheres all have "
      "albedo 0.5 and emit 1; the exact radiance is 2 everywhere.");
  const int material = addFurnaceBox(doc);
  MeshBuilder spheres;
  spheres.addUvSphere({-0.2, -0.4, -0.35}, 0.35, 48, 24, Facing::Outward);
  spheres.addUvSphere({0.45, -0.1, -0.2}, 0.08, 24, 12, Facing::Outward);
  doc.addMesh("furnace-spheres", spheres, material);
  doc.setCamera({.position = {0.0, 0.1, 0.9}, .target = {0.05, -0.3, -0.5}, .yfov = 1.0});
  return doc;
}

}  // namespace quartet::assetgen
