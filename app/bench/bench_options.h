#pragma once
// quartet-bench's settings: those every run shares, from the session's table
// (kBenchSessionSettings of session/setting_table.h), and the bench's own (benchOptionTable(),
// declared the same way): scenes, methods, schedule, seeds and the Performance section. Both
// tables give the command line, the range checks and OUT/results.json (benchSettingsJson).
#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "../environment_options.h"
#include "session/setting_table.h"

namespace quartet {

// The session's settings the bench's runs share and its command line offers.
inline constexpr std::string_view kBenchSessionSettings[] = {
    "width", "height", "photonsPerIteration", "seedCandidates", "threads", "maxDepth"};

inline bool benchOffersSetting(const SettingSpec& spec) {
  for (std::string_view key : kBenchSessionSettings)
    if (spec.key == key) return true;
  return false;
}

struct BenchOptions {
  std::vector<std::string> scenes{"cornell-box"};
  std::vector<std::string> methods{"sppm", "rapt", "fourchain"};
  double time = 10.0;
  int checkpoints = 8;
  double firstCheckpoint = 0.0;  // 0: budget / 2^(K-1), checkpoints doubling in time
  int seeds = 1;
  // What every run shares (kBenchSessionSettings): the bench renders at its references' 128².
  SessionSettings settings = [] {
    SessionSettings s;
    s.photon.width = s.photon.height = 128;
    return s;
  }();
  std::string references = "assets/references";
  std::string sceneDir = "assets/scenes";
  bool performance = true;
  double performanceTime = 60.0;
  std::vector<int> memorySizes{256, 512, 1024};
  bool memory4k = true;
  std::vector<std::string> gatherScenes{"assets/hard/glass-mirror-room.gltf"};
  std::vector<int> gatherSizes{128, 512, 1024};
  std::vector<std::string> scaleScenes;
  std::string effectScenes = "assets/blender";
  EnvironmentOptions environment;  // lights every scene of the run (references must match)
  // Where the outputs go and what is said: not settings of the measurements.
  std::string out;
  bool overwrite = false;
  bool quiet = false;
};

inline std::span<const SettingSpecOf<BenchOptions>> benchOptionTable() {
  using Spec = SettingSpecOf<BenchOptions>;
  // clang-format off
  static const Spec table[] = {
      {.key = "scenes", .flag = "--scenes", .label = "scenes",
       .help = "scenes: names in --scene-dir or .gltf paths, comma-separated",
       .field = [](BenchOptions& o) -> SettingField { return &o.scenes; }},
      {.key = "methods", .flag = "--methods", .label = "methods",
       .help = "methods, comma-separated: pt, sppm, rapt, fourchain, l0l3, ...",
       .field = [](BenchOptions& o) -> SettingField { return &o.methods; },
       .words = findSetting("method")->words},
      {.key = "time", .flag = "--time", .label = "seconds per run",
       .help = "seconds of rendering per run", .min = 0, .max = kSettingUnbounded, .minOpen = true,
       .field = [](BenchOptions& o) -> SettingField { return &o.time; }},
      {.key = "checkpoints", .flag = "--checkpoints", .label = "checkpoints",
       .help = "K checkpoints, log-spaced from --first-checkpoint to --time", .min = 1, .max = 1e6,
       .field = [](BenchOptions& o) -> SettingField { return &o.checkpoints; }},
      {.key = "firstCheckpoint", .flag = "--first-checkpoint", .label = "first checkpoint",
       .help = "seconds of the first checkpoint (default: time / 2^(K-1))",
       .min = 0, .max = kSettingUnbounded,
       .field = [](BenchOptions& o) -> SettingField { return &o.firstCheckpoint; },
       .zeroMeans = "time / 2^(K-1)"},
      {.key = "seeds", .flag = "--seeds", .label = "seeds",
       .help = "runs per scene and method, seeds 1..N", .min = 1, .max = 1000,
       .field = [](BenchOptions& o) -> SettingField { return &o.seeds; }},
      {.key = "references", .flag = "--references", .label = "references",
       .help = "directory of NAME.exr references (and NAME.mask.png masks)",
       .field = [](BenchOptions& o) -> SettingField { return &o.references; }},
      {.key = "sceneDir", .flag = "--scene-dir", .label = "scene folder",
       .help = "where bare scene names are looked up",
       .field = [](BenchOptions& o) -> SettingField { return &o.sceneDir; }},
      {.key = "performance", .flag = "--performance", .offFlag = "--no-performance",
       .label = "performance section",
       .help = "measure rays/s against raw Embree, paths/s per method, 1 to 2 thread scaling and "
               "peak memory against resolution into OUT/performance.csv and the report (default: "
               "on; pt is always included)",
       .field = [](BenchOptions& o) -> SettingField { return &o.performance; }},
      {.key = "performanceTime", .flag = "--performance-time", .label = "performance seconds",
       .help = "seconds aimed at for the whole performance section: the memory runs, then the "
               "rest (at least half) for rays and paths per second",
       .min = 0, .max = 1e6,
       .field = [](BenchOptions& o) -> SettingField { return &o.performanceTime; }},
      {.key = "memorySizes", .flag = "--memory-sizes", .label = "memory-run sizes",
       .help = "square image sizes of the peak-memory runs (one quartet-render process each, "
               "on the first scene)",
       .min = 1, .max = 16384,
       .field = [](BenchOptions& o) -> SettingField { return &o.memorySizes; }},
      {.key = "memory4k", .flag = "--memory-4k", .offFlag = "--no-memory-4k",
       .label = "4K memory run",
       .help = "one more peak-memory run: fourchain at 3840x2160 on the first scene, against "
               "the 3 GB budget (~3 GB and ~30 s; default: on)",
       .field = [](BenchOptions& o) -> SettingField { return &o.memory4k; }},
      {.key = "gatherScenes", .flag = "--gather-scenes", .label = "gather scenes",
       .help = "scenes (paths or names in --scene-dir) of the gather-scaling runs: one sppm "
               "iteration's light-pass cost per path at each --gather-sizes (none: skipped)",
       .field = [](BenchOptions& o) -> SettingField { return &o.gatherScenes; }},
      {.key = "gatherSizes", .flag = "--gather-sizes", .label = "gather sizes",
       .help = "square image sizes of the gather-scaling runs", .min = 1, .max = 16384,
       .field = [](BenchOptions& o) -> SettingField { return &o.gatherSizes; }},
      {.key = "scaleScenes", .flag = "--scale-scenes", .label = "scale scenes",
       .help = "large scenes (paths or names in --scene-dir; tools/scale_scenes.py writes them) "
               "whose load time and peak memory are measured: one quartet-render process each, "
               "its first sppm iteration at 256x144 (none: skipped)",
       .field = [](BenchOptions& o) -> SettingField { return &o.scaleScenes; }},
      {.key = "effectScenes", .flag = "--effect-scenes", .label = "effect scenes",
       .help = "folder of the Blender scenes whose effects' costs are measured (each with and "
               "without its effect, pt and sppm; empty: skipped)",
       .field = [](BenchOptions& o) -> SettingField { return &o.effectScenes; }},
  };
  // clang-format on
  return table;
}

// OUT/results.json: the session's settings every run used (settingsJson: each setting of the
// table, the environment light included; the bench's --methods and --time stand for the method
// and budget, which it sets per run) and the bench's own, so that every setting a figure depends
// on is recorded, by the keys every other sidecar uses.
inline nlohmann::json benchSettingsJson(const BenchOptions& o) {
  SessionSettings shared = o.settings;
  shared.environment = o.environment.settings();
  nlohmann::json settings = settingsJson(shared);
  for (const char* perRun : {"method", "budgetIterations", "budgetSeconds"}) settings.erase(perRun);
  return {
      {"quartet", "0.1"}, {"settings", settings}, {"bench", settingsJsonOf(benchOptionTable(), o)}};
}

}  // namespace quartet
