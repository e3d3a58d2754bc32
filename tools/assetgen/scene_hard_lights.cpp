// Hard scenes (assets/hard) about where the light is: sealed away, tiny and very bright, or
// inside glass.
#include "hard_scenes.h"

namespace quartet::assetgen {

namespace {

// A closed 3 × 2.5 × 3 m room around the origin (front faces inward) with its own floor
// material, the setting of most hard scenes.
void addRoom(GltfDocument& doc, glm::dvec3 wallAlbedo, glm::dvec3 floorAlbedo) {
  const int walls = doc.addMaterial(diffuseMaterial("walls", wallAlbedo));
  const int floor = doc.addMaterial(diffuseMaterial("floor", floorAlbedo));
  const Box room = Box::fromMinMax({-1.5, 0.0, -1.5}, {1.5, 2.5, 1.5});
  MeshBuilder wallMesh, floorMesh;
  wallMesh.addBox(room, Facing::Inward, kAllFaces & ~kFaceNegY);
  floorMesh.addBox(room, Facing::Inward, kFaceNegY);
  doc.addMesh("walls", wallMesh, walls);
  doc.addMesh("floor", floorMesh, floor);
}

// A small closed emitting cube (every face emits outward): a bulb that lights all directions
// without two coplanar back-to-back quads.
void addBulb(GltfDocument& doc, glm::dvec3 centre, double halfSide, double strength) {
  const int light = doc.addMaterial(emitterMaterial("bulb", {1.0, 0.9, 0.75}, strength));
  MeshBuilder bulb;
  bulb.addBox(Box::fromMinMax(centre - halfSide, centre + halfSide), Facing::Outward);
  doc.addMesh("bulb", bulb, light);
}

}  // namespace

// Stresses: no light path can reach the camera. The only light, a small emitting cube, hangs
// inside a closed box with 20 cm walls (a 30 cm inward cavity inside a 70 cm outward shell), so
// every T_c > 0 chain stays unseeded, b_c stays unknown, and the exact image is black; the
// statistics must say no visible path was found. A photon inside is at least 0.33 m from any
// outside surface whose facing normal agrees with its own (bulb face to shell face), so as long
// as the SPPM radii stay below that (true from 16 × 16 pixels up at the default radius) no
// photon can leak through the walls by the kernel either. (A one-sided quad lamp would not do:
// photons slip round its edge onto its back, whose facing normal points out of the box.)
GltfDocument sealedLight() {
  GltfDocument doc(
      "Sealed light: the only light is inside a closed box with 20 cm walls floating in a room; "
      "no light path can reach the camera, so the exact image is black.");
  addRoom(doc, {0.6, 0.6, 0.6}, {0.5, 0.5, 0.5});
  const int box = doc.addMaterial(diffuseMaterial("sealed-box", {0.7, 0.7, 0.7}));
  MeshBuilder shell;
  shell.addBox(Box::fromMinMax({-0.35, 0.3, -0.35}, {0.35, 1.0, 0.35}), Facing::Outward);
  shell.addBox(Box::fromMinMax({-0.15, 0.5, -0.15}, {0.15, 0.8, 0.15}), Facing::Inward);
  doc.addMesh("sealed-box", shell, box);
  addBulb(doc, {0.0, 0.65, 0.0}, 0.02, 1000.0);

  CameraSpec camera;
  camera.position = {1.2, 1.5, 1.3};
  camera.target = {0.0, 0.65, 0.0};
  camera.yfov = 0.9;
  doc.setCamera(camera);
  return doc;
}

// Stresses: a kernel that reaches through a thin wall. A box with 2 cm walls (an
// outward shell and, 2 cm inside it, an inward one) stands on the room's floor with a light
// inside; the camera outside sees the box and the floor round its base. The exact image is
// black. Photons land on the box's inner floor 2 cm above the room's floor, facing the same way,
// so a ball kernel (or a disc as thick as r/2) whose radius exceeds a few centimetres paints a
// halo round the base; at the resolutions the tests use the radius is 5–10× the wall. The
// outer shell has no bottom face: the floor closes it (two coincident faces would z-fight).
GltfDocument thinWalledBox() {
  GltfDocument doc(
      "Thin-walled box: a light inside a closed box with 2 cm walls standing on the floor of a "
      "dark room; the camera outside sees no light, so the exact image is black.");
  addRoom(doc, {0.6, 0.6, 0.6}, {0.5, 0.5, 0.5});
  const int box = doc.addMaterial(diffuseMaterial("thin-box", {0.7, 0.7, 0.7}));
  constexpr double kWall = 0.02;
  MeshBuilder shell;
  shell.addBox(Box::fromMinMax({-0.3, 0.0, -0.3}, {0.3, 0.5, 0.3}), Facing::Outward,
               kAllFaces & ~kFaceNegY);
  shell.addBox(
      Box::fromMinMax({-0.3 + kWall, kWall, -0.3 + kWall}, {0.3 - kWall, 0.5 - kWall, 0.3 - kWall}),
      Facing::Inward);
  doc.addMesh("thin-box", shell, box);
  addBulb(doc, {0.0, 0.25, 0.0}, 0.02, 1000.0);

  doc.setCamera({.position = {1.1, 0.9, 1.2}, .target = {0.0, 0.1, 0.0}, .yfov = 0.9});
  doc.setExtra("wallThickness", kWall);
  return doc;
}

// Stresses: a gather whose cost grows with the image. A closed room with a glass and
// a mirror sphere (16k triangles each) and a ceiling light; the camera inside sees both, so
// measurement points seen through them carry footprints magnified by the curved surfaces, and
// a grid sized by the largest radius makes every photon scan many candidates at high
// resolution. docs/performance.md has its light-pass cost per path at 128², 512² and 1024²
// (measured with quartet-render; the bench's performance section does not cover it yet).
GltfDocument glassMirrorRoom() {
  GltfDocument doc(
      "Glass and mirror room: a closed diffuse room with a glass sphere and a mirror sphere seen "
      "by a camera inside, lit by a ceiling panel.");
  addRoom(doc, {0.7, 0.7, 0.7}, {0.6, 0.6, 0.6});
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int mirror = doc.addMaterial(mirrorMaterial("mirror", {0.9, 0.9, 0.9}));
  const int light = doc.addMaterial(emitterMaterial("ceiling-light", {1.0, 0.95, 0.85}, 15.0));
  MeshBuilder glassBall, mirrorBall, lamp;
  glassBall.addUvSphere({-0.55, 0.5, -0.3}, 0.5, 128, 64, Facing::Outward);
  mirrorBall.addUvSphere({0.6, 0.5, -0.5}, 0.5, 128, 64, Facing::Outward);
  lamp.addRect({0.0, 2.49, 0.0}, {0.4, 0, 0}, {0, 0, 0.4});
  doc.addMesh("glass-sphere", glassBall, glass);
  doc.addMesh("mirror-sphere", mirrorBall, mirror);
  doc.addMesh("ceiling-light", lamp, light);
  doc.setCamera({.position = {0.0, 1.2, 1.4}, .target = {0.0, 0.5, -0.4}, .yfov = 1.0});
  return doc;
}

// Stresses: dynamic range. A 2 mm square light of radiance 2e8 (seen directly by the camera)
// lights walls whose radiance is ~30, a range of ~6e6; a glass ball below it focuses it into a
// floor caustic brighter still. Light sampling divides by an area of 4e-6 m², photon fluxes
// are 2e8 × π × 4e-6, and a pixel that sees the light holds a huge rare value: sums, ratios
// and the Metropolis targets must stay finite and the rest of the image must not be swamped.
GltfDocument tinyBrightLight() {
  GltfDocument doc(
      "Tiny bright light: a 2 mm light of radiance 2e8 above a glass ball that focuses it onto the "
      "floor; the lit walls' radiance is about 30, a dynamic range above 1e6.");
  addRoom(doc, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  constexpr double kRadiance = 2e8;
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  const int light = doc.addMaterial(emitterMaterial("tiny-light", {1.0, 1.0, 1.0}, kRadiance));
  // Ball lens of radius 0.15: for a source 0.75 m above its centre the image forms
  // 1/(1/f − 1/0.75) ≈ 0.32 m below it (f = nR/(2(n − 1)) = 0.225 m), on the floor.
  MeshBuilder ball, lamp;
  ball.addUvSphere({0.0, 0.33, 0.0}, 0.15, 16, 8, Facing::Outward);
  lamp.addRect({0.0, 1.08, 0.0}, {0.001, 0, 0}, {0, 0, 0.001});
  doc.addMesh("glass-ball", ball, glass);
  doc.addMesh("tiny-light", lamp, light);

  CameraSpec camera;
  camera.position = {1.2, 1.2, 1.2};
  camera.target = {0.0, 0.4, 0.0};
  camera.yfov = 0.9;
  doc.setCamera(camera);
  doc.setExtra("lightRadiance", kRadiance);
  return doc;
}

// Stresses: every light path starts with refractions (L S S …): the bulb sits at the centre of a
// glass sphere, so next-event estimation from outside is always blocked by the glass and the
// path tracer sees the room lit only by paths that happen to refract into the bulb.
GltfDocument lightInGlassSphere() {
  GltfDocument doc(
      "Light in a glass sphere: a small emitting cube at the centre of a glass ball (IOR 1.5) "
      "lights the room only through the glass.");
  addRoom(doc, {0.6, 0.6, 0.6}, {0.5, 0.5, 0.5});
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  MeshBuilder ball;
  ball.addUvSphere({0.0, 0.8, 0.0}, 0.3, 16, 8, Facing::Outward);
  doc.addMesh("glass-ball", ball, glass);
  addBulb(doc, {0.0, 0.8, 0.0}, 0.03, 200.0);

  CameraSpec camera;
  camera.position = {1.1, 1.3, 1.2};
  camera.target = {0.0, 0.6, 0.0};
  camera.yfov = 0.9;
  doc.setCamera(camera);
  return doc;
}

// Stresses: total internal reflection traps. The bulb sits inside an axis-aligned glass cube
// (IOR 1.5, critical angle 41.8°); reflection off a cube face keeps each |direction component|,
// so a ray with every component below cos 41.8° = 0.745 is reflected forever. Many light paths
// therefore bounce until the depth limit without a single non-delta vertex: nothing to deposit,
// T_c = 0, and the chains must not get stuck there.
GltfDocument tirTrap() {
  GltfDocument doc(
      "TIR trap: a small emitting cube inside an axis-aligned glass cube (IOR 1.5); light "
      "leaving the bulb at steep angles to every face is trapped by total internal reflection.");
  addRoom(doc, {0.6, 0.6, 0.6}, {0.5, 0.5, 0.5});
  const int glass = doc.addMaterial(glassMaterial("glass", 1.5));
  MeshBuilder cube;
  cube.addBox(Box::fromMinMax({-0.2, 0.4, -0.2}, {0.2, 0.8, 0.2}), Facing::Outward);
  doc.addMesh("glass-cube", cube, glass);
  addBulb(doc, {0.0, 0.6, 0.0}, 0.03, 200.0);

  CameraSpec camera;
  camera.position = {1.1, 1.3, 1.2};
  camera.target = {0.0, 0.5, 0.0};
  camera.yfov = 0.9;
  doc.setCamera(camera);
  return doc;
}

}  // namespace quartet::assetgen
