#pragma once
// quartet-bench's Performance section: what it measures, on which scenes, within what budget.
#include <filesystem>
#include <string>
#include <vector>

#include "bench/performance_report.h"
#include "bench/performance_results.h"
#include "integrator/photon_integrator.h"
#include "scene/environment.h"

namespace quartet {

struct PerformanceOptions {
  EnvironmentSettings environment;            // lights the timed scenes (not the memory runs)
  std::vector<std::filesystem::path> scenes;  // rays and paths per second for each
  std::vector<std::string> methods;           // the bench's; pt is added when missing
  // The bench's runs' settings (size, depth, M, seeding; its threads those of the memory runs):
  // every measurement starts from them, each setting its own size or threads where it needs to.
  PhotonSettings settings = [] {
    PhotonSettings s;
    s.width = s.height = 128;
    return s;
  }();
  double budgetSeconds = 60.0;                   // the whole section (see measurePerformance)
  std::vector<int> memorySizes{256, 512, 1024};  // square images, on the first scene
  // The 4K memory-budget run: fourchain at 3840×2160 on the first scene, its peak against 3 GB.
  bool memory4k = true;
  // Light-pass cost per path against image size (square), sppm, 2 threads, on these scenes.
  std::vector<std::filesystem::path> gatherScenes;
  std::vector<int> gatherSizes{128, 512, 1024};
  // Load time and peak memory of one quartet-render process per scene (its first sppm iteration
  // at 256×144): scenes at users' scale, instanced or not.
  std::vector<std::filesystem::path> scaleScenes;
  // Cost of each effect on the scenes that call for it: scenes of this folder (the Blender scenes)
  // with one effect and without it; empty: not measured. Missing files are skipped with a note.
  std::filesystem::path effectScenes = "assets/blender";
  std::filesystem::path renderExecutable;  // quartet-render, for the memory runs
  bool quiet = false;
};

struct PerformanceOutcome {
  std::vector<PerformanceRow> rows;
  PerformanceContext context;
};

// Memory and gather runs first (a fixed amount of work), then what they left of the budget, but at
// least half of it: a sixth to the effects' costs, the rest split evenly over the scenes, a third
// to rays per second and two thirds to paths per second. The section thus takes max(budget, memory
// runs + budget / 2). Each timed measurement runs at least one round, so a tiny budget is overrun
// rather than left without figures. Throws std::runtime_error (one line) when a measurement cannot
// run.
PerformanceOutcome measurePerformance(const PerformanceOptions& options);

}  // namespace quartet
