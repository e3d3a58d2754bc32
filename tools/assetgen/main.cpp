// quartet-assetgen OUTDIR [--set scenes|hard] [--only NAME] [--furnace-albedo R]
//                         [--furnace-emission E]
// (Re)writes one set of scenes into OUTDIR: the committed assets/scenes and assets/hard are its
// output for --set scenes (the default) and --set hard.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hard_scenes.h"
#include "scenes.h"

namespace {

namespace ag = quartet::assetgen;
using ag::GltfDocument;

struct SceneEntry {
  std::string name;
  std::function<GltfDocument()> build;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes Quartet's glTF test scenes (deterministic: same bytes on every run)."};
  std::filesystem::path outDir;
  std::string set = "scenes";
  std::string only;
  ag::FurnaceParams furnace;
  app.add_option("OUTDIR", outDir, "folder to (re)write the scenes into")->required();

  const std::vector<SceneEntry> shipped = {
      {"cornell-box", ag::cornellBox},
      {"cornell-spheres", ag::cornellSpheres},
      {"door-ajar", ag::doorAjar},
      {"caustic-glass", ag::causticGlass},
      {"furnace", [&furnace] { return ag::furnace(furnace); }},
  };
  const std::vector<SceneEntry> hard = {
      {"door-nearly-closed", ag::doorNearlyClosed},
      {"keyhole", ag::keyhole},
      {"sealed-light", ag::sealedLight},
      {"thin-walled-box", ag::thinWalledBox},
      {"glass-mirror-room", ag::glassMirrorRoom},
      {"tiny-bright-light", ag::tinyBrightLight},
      {"sds", ag::specularDiffuseSpecular},
      {"light-in-glass-sphere", ag::lightInGlassSphere},
      {"camera-inside-object", ag::cameraInsideObject},
      {"degenerate-geometry", ag::degenerateGeometry},
      {"scale-1e-3", [] { return ag::scaledRoom(1e-3); }},
      {"scale-1e5", [] { return ag::scaledRoom(1e5); }},
      {"ior-one", ag::iorOneFurnace},
      {"furnace-spheres", ag::furnaceSpheres},
      {"tir-trap", ag::tirTrap},
  };
  const std::map<std::string, const std::vector<SceneEntry>*> sets = {{"scenes", &shipped},
                                                                      {"hard", &hard}};
  std::vector<std::string> setNames, sceneNames;
  for (const auto& [name, scenes] : sets) {
    setNames.push_back(name);
    for (const SceneEntry& s : *scenes) sceneNames.push_back(s.name);
  }
  app.add_option("--set", set,
                 "which scenes: 'scenes' (shipped, default) or 'hard' (assets/hard/: the scenes "
                 "built to break the renderer)")
      ->check(CLI::IsMember(setNames));
  app.add_option("--only", only, "write just this scene of the set")
      ->check(CLI::IsMember(sceneNames));
  app.add_option("--furnace-albedo", furnace.albedo, "furnace wall albedo rho in [0, 1)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--furnace-emission", furnace.emission, "furnace wall radiance Le >= 0")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  const std::vector<SceneEntry>& scenes = *sets.at(set);
  if (!only.empty()) {
    bool inSet = false;
    for (const SceneEntry& s : scenes) inSet |= s.name == only;
    if (!inSet) {
      std::fprintf(stderr, "quartet-assetgen: --only %s: no such scene in --set %s\n", only.c_str(),
                   set.c_str());
      return 2;
    }
  }
  try {
    std::filesystem::create_directories(outDir);
    for (const SceneEntry& scene : scenes) {
      if (!only.empty() && scene.name != only) continue;
      const auto written = scene.build().write(outDir, scene.name);
      std::printf("%-21s %6zu triangles  %s (%zu B) + %s (%zu B)\n", scene.name.c_str(),
                  written.triangles, written.gltfPath.string().c_str(), written.gltfBytes,
                  written.binPath.filename().string().c_str(), written.binBytes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-assetgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
