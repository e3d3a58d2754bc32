// quartet-bench: equal-time accuracy benchmark. For each scene x method x seed, one run of
// --time seconds whose image is compared with the scene's reference at log-spaced checkpoints
// (bench/checkpoint_schedule.h); writes OUT/results.csv, OUT/results.json (every setting of the
// runs, bench_options.h) and OUT/report.md. With the performance figures on (the default), first
// measures rays and paths per second, thread scaling and peak memory against resolution
// (bench_performance.h) into OUT/performance.csv and a Performance section of the report.
#include <CLI/CLI.hpp>

#include "../cli_support.h"
#include "../environment_options.h"
#include "../setting_options.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_clock.h"
#include "bench/bench_reference.h"
#include "bench/bench_report.h"
#include "bench/bench_results.h"
#include "bench/checkpoint_schedule.h"
#include "bench/memory_probe.h"
#include "bench_options.h"
#include "bench_performance.h"
#include "integrator/progressive_integrator.h"
#include "integrator/render_methods.h"
#include "io/atomic_file.h"
#include "io/png_io.h"
#include "metrics/error_metrics.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"

namespace {

using namespace quartet;
namespace fs = std::filesystem;

using Options = BenchOptions;

int fail(const std::string& message) {
  return quartet::failWith("quartet-bench", message);
}

// A scene is a .gltf/.glb path or a bare name looked up in --scene-dir; its reference is named
// by the file stem.
fs::path scenePath(const Options& o, const std::string& scene) {
  const fs::path p(scene);
  if (p.has_extension()) return p;
  return fs::path(o.sceneDir) / (scene + ".gltf");
}

std::string checkOptions(Options& o) {
  if (o.scenes.empty() || o.methods.empty()) return "give at least one scene and one method";
  // The bench's own ranges and the shared settings', as every renderer checks them.
  if (std::string problem = checkSettingRanges(benchOptionTable(), o); !problem.empty())
    return problem;
  for (std::string_view key : kBenchSessionSettings)
    if (std::string problem = checkSettingRange(*findSetting(key), o.settings); !problem.empty())
      return problem;
  // A bad environment is refused before the memory runs, not after them.
  if (std::string problem = validateEnvironmentSettings(o.environment.settings()); !problem.empty())
    return problem;
  if (std::string problem = environmentFileProblem(o.environment.settings()); !problem.empty())
    return problem;
  if (o.firstCheckpoint == 0.0) o.firstCheckpoint = doublingFirstCheckpoint(o.time, o.checkpoints);
  try {
    logSpacedCheckpoints(o.firstCheckpoint, o.time, o.checkpoints);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// The peak-memory runs spawn the quartet-render installed beside this executable.
fs::path memoryRunRenderer() {
  try {
    return siblingExecutable("quartet-render");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " (the peak-memory runs need it; or pass --no-performance)");
  }
}

// Every run's settings: the shared ones of the command line, the run's seed, no chain images.
PhotonSettings runSettings(const Options& o, uint64_t seed) {
  PhotonSettings s = o.settings.photon;
  s.seed = seed;
  s.chainImages = false;  // the bench reads the estimate only
  return s;
}

// OUT/images/NAME.png, clamp tone curve at exposure 0 for every method and the reference alike.
void writeEqualTimeImage(const Options& o, const std::string& name, const Image& image) {
  const fs::path dir = fs::path(o.out) / "images";
  fs::create_directories(dir);
  writePng(dir / (name + ".png"), image, DisplayTransform{},
           o.overwrite ? Overwrite::Yes : Overwrite::No);
}

// One method's run inside an interleaved benchmark: its renderer, the time charged to it and
// the checkpoints it has recorded.
struct InterleavedRun {
  std::string method;
  std::unique_ptr<ProgressiveIntegrator> run;
  double seconds = 0.0, cpu = 0.0;
  std::size_t recorded = 0;
};

// Every method of one scene and seed, interleaved in time slices of one iteration: the method
// with the least wall time charged so far steps next, so a change in the machine's load (other
// processes on 2 shared cores) falls on every method alike instead of on whichever ran at that
// moment. Each method is charged the wall and CPU time of its own steps only; evaluating the
// metrics at a checkpoint is not charged.
void benchmarkInterleaved(const Options& o, const std::string& sceneName, const Scene& scene,
                          const EmbreeBvh& bvh, const Camera& camera, const BenchReference& ref,
                          uint64_t seed, const std::vector<double>& schedule,
                          std::vector<BenchRow>& rows) {
  std::vector<InterleavedRun> runs;
  for (const std::string& method : o.methods)
    runs.push_back({method, makeIntegrator(scene, bvh, camera, method, runSettings(o, seed))});
  for (;;) {
    InterleavedRun* next = nullptr;
    for (InterleavedRun& r : runs)
      if (r.recorded < schedule.size() && (!next || r.seconds < next->seconds)) next = &r;
    if (!next) break;
    InterleavedRun& r = *next;
    const double start = wallSeconds();
    const double cpuStart = cpuSeconds();
    r.run->step();
    r.seconds += wallSeconds() - start;
    r.cpu += cpuSeconds() - cpuStart;
    const std::size_t due = checkpointsDue(schedule, r.seconds);
    if (due <= r.recorded) continue;
    const std::vector<float> image = r.run->radiance();
    const ProgressiveStats st = r.run->progressiveStats();
    BenchRow row{sceneName,     r.method, seed, 0,  r.seconds, r.cpu,
                 st.iterations, st.paths, {},   {}, {}};
    row.whole = computeErrorMetrics(image, ref.image.rgb);
    if (!ref.mask.empty()) row.hard = computeErrorMetrics(image, ref.image.rgb, ref.mask);
    // The photon term against the reference's indirect light (the path tracer has no such term).
    if (!ref.indirect.empty())
      if (const std::vector<float> photons = r.run->photonRadiance(); !photons.empty())
        row.indirect = computeErrorMetrics(photons, ref.indirect);
    // One iteration can pass several checkpoints; each gets the image at that boundary.
    for (; r.recorded < due; ++r.recorded) {
      row.checkpoint = static_cast<int>(r.recorded);
      rows.push_back(row);
    }
    // The image at equal time, for tools/bench_plots.py's side-by-side crops.
    if (seed == 1 && r.recorded == schedule.size())
      writeEqualTimeImage(o, sceneName + "-" + r.method,
                          Image{o.settings.photon.width, o.settings.photon.height, image});
    if (!o.quiet)
      std::fprintf(
          stderr, "%s %s seed %llu: %.2fs, %llu iterations, relMSE %.4g (eps 1e-3: %.4g)\n",
          sceneName.c_str(), r.method.c_str(), static_cast<unsigned long long>(seed), r.seconds,
          static_cast<unsigned long long>(row.iterations), row.whole.relMse, row.whole.relMseFine);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "quartet-bench: equal-time accuracy benchmark of Quartet's methods against reference "
      "images.\n"
      "Writes OUT/results.csv (one row per scene, method, seed and checkpoint), OUT/results.json\n"
      "(every setting of the runs), OUT/report.md and, unless --no-performance,\n"
      "OUT/performance.csv (rays and paths per second, thread scaling, peak memory against\n"
      "resolution: a Performance section of the report);\n"
      "plot with: python3 tools/bench_plots.py OUT/results.csv OUT"};
  addSettingOptions(app, benchOptionTable(), o);
  addSettingOptions(app, o.settings, benchOffersSetting);
  app.add_option("--out", o.out, "output directory")->required();
  app.add_flag("--overwrite", o.overwrite,
               "replace an existing OUT/results.csv, results.json and report.md");
  app.add_flag("--quiet", o.quiet, "no progress lines");
  addEnvironmentOptions(app, o.environment);
  if (std::optional<int> code = quartet::parseCommandLine(app, argc, argv, "quartet-bench"))
    return *code;
  if (std::string problem = checkOptions(o); !problem.empty()) return fail(problem);
  const Overwrite overwrite = o.overwrite ? Overwrite::Yes : Overwrite::No;
  const std::vector<double> schedule =
      logSpacedCheckpoints(o.firstCheckpoint, o.time, o.checkpoints);

  try {
    const fs::path out(o.out);
    const fs::path csvPath = out / "results.csv", reportPath = out / "report.md";
    const fs::path settingsPath = out / "results.json";
    const fs::path performancePath = out / "performance.csv";
    // Everything that can be refused is refused before the first run: outputs, the renderer
    // the memory runs need, then references.
    requireWritableDestination(csvPath, overwrite);
    requireWritableDestination(reportPath, overwrite);
    requireWritableDestination(settingsPath, overwrite);
    for (const std::string& scene : o.scenes) {
      const std::string stem = scenePath(o, scene).stem().string();
      requireWritableDestination(out / "images" / (stem + "-reference.png"), overwrite);
      for (const std::string& method : o.methods)
        requireWritableDestination(out / "images" / (stem + "-" + method + ".png"), overwrite);
    }
    PerformanceOptions po;
    if (o.performance) {
      requireWritableDestination(performancePath, overwrite);
      if (!o.memorySizes.empty() || o.memory4k) po.renderExecutable = memoryRunRenderer();
    }
    std::vector<BenchReference> references;
    for (const std::string& scene : o.scenes)
      references.push_back(loadBenchReference(o.references, scenePath(o, scene).stem().string(),
                                              o.settings.photon.width, o.settings.photon.height));

    // Performance first: it is bounded, and a measurement that cannot run fails before the
    // long accuracy runs rather than after them.
    PerformanceOutcome performance;
    if (o.performance) {
      for (const std::string& scene : o.scenes) po.scenes.push_back(scenePath(o, scene));
      po.methods = o.methods;
      po.settings = o.settings.photon;
      po.budgetSeconds = o.performanceTime;
      po.memorySizes = o.memorySizes;
      po.memory4k = o.memory4k;
      po.environment = o.environment.settings();
      for (const std::string& scene : o.gatherScenes)
        po.gatherScenes.push_back(scenePath(o, scene));
      for (const std::string& scene : o.scaleScenes) po.scaleScenes.push_back(scenePath(o, scene));
      po.gatherSizes = o.gatherSizes;
      po.effectScenes = o.effectScenes;
      po.quiet = o.quiet;
      performance = measurePerformance(po);
    }

    std::vector<BenchRow> rows;
    for (std::size_t s = 0; s < o.scenes.size(); ++s) {
      const fs::path path = scenePath(o, o.scenes[s]);
      const std::string name = path.stem().string();
      Scene scene = loadGltfScene(path.string(), o.environment.settings());
      std::vector<std::string> warnings = scene.warnings;
      const Camera camera = selectCamera(scene, "", &warnings);
      for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      const EmbreeBvh bvh(scene);
      writeEqualTimeImage(o, name + "-reference", references[s].image);
      for (int seed = 1; seed <= o.seeds; ++seed)
        benchmarkInterleaved(o, name, scene, bvh, camera, references[s],
                             static_cast<uint64_t>(seed), schedule, rows);
    }
    fs::create_directories(out);
    writeFileAtomically(csvPath, formatResultsCsv(rows), overwrite);
    const std::string settings = benchSettingsJson(o).dump(2);
    writeFileAtomically(settingsPath, settings + "\n", overwrite);
    std::string report = formatBenchReport(rows);
    if (o.performance) {
      writeFileAtomically(performancePath, formatPerformanceCsv(performance.rows), overwrite);
      report += formatPerformanceReport(performance.rows, performance.context);
      std::printf("wrote %s (%zu rows)\n", performancePath.c_str(), performance.rows.size());
    }
    report += "\n## Settings\n\nEvery setting of the runs (as in " +
              settingsPath.filename().string() + "):\n\n```json\n" + settings + "\n```\n";
    writeFileAtomically(reportPath, report, overwrite);
    std::printf("wrote %s (%zu rows), %s, %s\n", csvPath.c_str(), rows.size(), settingsPath.c_str(),
                reportPath.c_str());
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
