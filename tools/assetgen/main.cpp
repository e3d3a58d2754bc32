// quartet-assetgen OUTDIR [--only NAME] [--furnace-albedo R] [--furnace-emission E]
// (Re)writes the shipped scenes into OUTDIR; the committed assets/scenes are its output.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenes.h"

namespace {

using quartet::assetgen::GltfDocument;

struct SceneEntry {
  std::string name;
  std::function<GltfDocument()> build;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes Quartet's glTF test scenes (deterministic: same bytes on every run)."};
  std::filesystem::path outDir;
  std::string only;
  quartet::assetgen::FurnaceParams furnace;
  app.add_option("OUTDIR", outDir, "folder to (re)write the scenes into")->required();

  const std::vector<SceneEntry> scenes = {
      {"cornell-box", quartet::assetgen::cornellBox},
      {"cornell-spheres", quartet::assetgen::cornellSpheres},
      {"door-ajar", quartet::assetgen::doorAjar},
      {"caustic-glass", quartet::assetgen::causticGlass},
      {"furnace", [&furnace] { return quartet::assetgen::furnace(furnace); }},
  };
  std::vector<std::string> names;
  for (const SceneEntry& s : scenes) names.push_back(s.name);
  app.add_option("--only", only, "write just this scene")->check(CLI::IsMember(names));
  app.add_option("--furnace-albedo", furnace.albedo, "furnace wall albedo rho in [0, 1)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--furnace-emission", furnace.emission, "furnace wall radiance Le >= 0")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    std::filesystem::create_directories(outDir);
    for (const SceneEntry& scene : scenes) {
      if (!only.empty() && scene.name != only) continue;
      const auto written = scene.build().write(outDir, scene.name);
      std::printf("%-16s %6zu triangles  %s (%zu B) + %s (%zu B)\n", scene.name.c_str(),
                  written.triangles, written.gltfPath.string().c_str(), written.gltfBytes,
                  written.binPath.filename().string().c_str(), written.binBytes);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-assetgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
