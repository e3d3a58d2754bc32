// quartet-bench: equal-time accuracy benchmark. For each scene x method x seed, one run of
// --time seconds whose image is compared with the scene's reference at log-spaced checkpoints
// (renderer/bench/checkpoint_schedule.h); writes OUT/results.csv and OUT/report.md.
#include <CLI/CLI.hpp>

#include "../cli_support.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_reference.h"
#include "bench/bench_report.h"
#include "bench/bench_results.h"
#include "bench/checkpoint_schedule.h"
#include "bench_clock.h"
#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "io/atomic_file.h"
#include "metrics/error_metrics.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"

namespace {

using namespace quartet;
namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> scenes{"cornell-box"};
  std::vector<std::string> methods{"sppm", "rapt", "fourchain"};
  double time = 10.0;
  int checkpoints = 8;
  double firstCheckpoint = 0.0;  // 0: budget / 2^(K-1), checkpoints doubling in time
  int seeds = 1;
  int width = 128, height = 128;
  uint64_t photons = 100000;
  int seedCandidates = 100000;
  int threads = 0;
  int maxDepth = 16;
  std::string references = "assets/references";
  std::string sceneDir = "assets/scenes";
  std::string out;
  bool overwrite = false;
  bool quiet = false;
};

int fail(const std::string& message) { return quartet::failWith("quartet-bench", message); }

// A scene is a .gltf/.glb path or a bare name looked up in --scene-dir; its reference is named
// by the file stem.
fs::path scenePath(const Options& o, const std::string& scene) {
  const fs::path p(scene);
  if (p.has_extension()) return p;
  return fs::path(o.sceneDir) / (scene + ".gltf");
}

std::string checkOptions(Options& o) {
  if (o.scenes.empty() || o.methods.empty()) return "give at least one scene and one method";
  for (const std::string& m : o.methods)
    if (m != "pt" && !findPhotonMethod(m)) return "unknown method '" + m + "'";
  if (o.seeds < 1 || o.seeds > 1000) return "--seeds must be in 1..1000";
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    return "image size is outside 1..16384";
  if (o.photons < 1) return "--photons must be at least 1";
  if (o.firstCheckpoint == 0.0) o.firstCheckpoint = doublingFirstCheckpoint(o.time, o.checkpoints);
  try {
    logSpacedCheckpoints(o.firstCheckpoint, o.time, o.checkpoints);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// One progressive renderer behind the bench's loop: a step is a path-tracer pass or a photon
// iteration.
struct Run {
  std::unique_ptr<PathTracer> tracer;
  std::unique_ptr<PhotonIntegrator> photons;
  void step() { tracer ? tracer->renderPass() : photons->runIteration(); }
  uint64_t iterations() const {
    return tracer ? tracer->film().samplesPerPixel() : photons->stats().iterations;
  }
  uint64_t lightPaths() const {
    return tracer ? tracer->stats().samples : photons->stats().lightPaths;
  }
  std::vector<float> image() const {
    return tracer ? tracer->film().meanRgb() : photons->radiance();
  }
};

Run startRun(const Options& o, const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
             const std::string& method, uint64_t seed) {
  Run run;
  if (method == "pt") {
    PathTracerSettings ps;
    ps.width = o.width;
    ps.height = o.height;
    ps.maxDepth = o.maxDepth;
    ps.seed = seed;
    ps.threads = o.threads;
    run.tracer = std::make_unique<PathTracer>(scene, bvh, camera, ps);
    return run;
  }
  PhotonSettings ps;
  ps.method = method;
  ps.width = o.width;
  ps.height = o.height;
  ps.seed = seed;
  ps.threads = o.threads;
  ps.maxDepth = o.maxDepth;
  ps.photonsPerIteration = o.photons;
  ps.seedCandidates = o.seedCandidates;
  if (std::string problem = validatePhotonSettings(ps); !problem.empty())
    throw std::runtime_error(problem);
  run.photons = std::make_unique<PhotonIntegrator>(scene, bvh, camera, ps);
  return run;
}

// Times only the rendering steps: evaluating the metrics at a checkpoint is not charged to the
// method.
void benchmark(const Options& o, const std::string& sceneName, const Scene& scene,
               const EmbreeBvh& bvh, const Camera& camera, const BenchReference& ref,
               const std::string& method, uint64_t seed, const std::vector<double>& schedule,
               std::vector<BenchRow>& rows) {
  Run run = startRun(o, scene, bvh, camera, method, seed);
  double seconds = 0.0, cpu = 0.0;
  std::size_t recorded = 0;
  while (recorded < schedule.size()) {
    const double start = wallSeconds();
    const double cpuStart = cpuSeconds();
    run.step();
    seconds += wallSeconds() - start;
    cpu += cpuSeconds() - cpuStart;
    const std::size_t due = checkpointsDue(schedule, seconds);
    if (due <= recorded) continue;
    const std::vector<float> image = run.image();
    BenchRow row{sceneName,        method,           seed, 0, seconds, cpu,
                 run.iterations(), run.lightPaths(), {},   {}};
    row.whole = computeErrorMetrics(image, ref.image.rgb);
    if (!ref.mask.empty()) row.hard = computeErrorMetrics(image, ref.image.rgb, ref.mask);
    // One iteration can pass several checkpoints; each gets the image at that boundary.
    for (; recorded < due; ++recorded) {
      row.checkpoint = static_cast<int>(recorded);
      rows.push_back(row);
    }
    if (!o.quiet)
      std::fprintf(stderr, "%s %s seed %llu: %.2fs, %llu iterations, relMSE %.4g\n",
                   sceneName.c_str(), method.c_str(), static_cast<unsigned long long>(seed),
                   seconds, static_cast<unsigned long long>(row.iterations), row.whole.relMse);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "quartet-bench: equal-time accuracy benchmark of Quartet's methods against reference "
      "images.\n"
      "Writes OUT/results.csv (one row per scene, method, seed and checkpoint) and OUT/report.md;\n"
      "plot with: python3 tools/bench_plots.py OUT/results.csv OUT"};
  app.add_option("--scenes", o.scenes,
                 "scenes: names in --scene-dir or .gltf paths, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--methods", o.methods,
                 "methods, comma-separated: pt, sppm, rapt, fourchain, l0l3, ...")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--time", o.time, "seconds of rendering per run")->capture_default_str();
  app.add_option("--checkpoints", o.checkpoints,
                 "K checkpoints, log-spaced from --first-checkpoint to --time")
      ->capture_default_str();
  app.add_option("--first-checkpoint", o.firstCheckpoint,
                 "seconds of the first checkpoint (default: time / 2^(K-1))");
  app.add_option("--seeds", o.seeds, "runs per scene and method, seeds 1..N")
      ->capture_default_str();
  app.add_option("--width", o.width, "image width; must match the references")
      ->capture_default_str();
  app.add_option("--height", o.height, "image height; must match the references")
      ->capture_default_str();
  app.add_option("--photons", o.photons, "light paths per iteration (photon methods)")
      ->capture_default_str();
  app.add_option("--seed-candidates", o.seedCandidates, "uniform candidates for seeding the chains")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads, 0 = all cores")->capture_default_str();
  app.add_option("--max-depth", o.maxDepth, "maximum scattering events per path")
      ->capture_default_str();
  app.add_option("--references", o.references,
                 "directory of NAME.exr references (and NAME.mask.png masks)")
      ->capture_default_str();
  app.add_option("--scene-dir", o.sceneDir, "where bare scene names are looked up")
      ->capture_default_str();
  app.add_option("--out", o.out, "output directory")->required();
  app.add_flag("--overwrite", o.overwrite, "replace an existing OUT/results.csv and OUT/report.md");
  app.add_flag("--quiet", o.quiet, "no progress lines");
  if (std::optional<int> code = quartet::parseCommandLine(app, argc, argv, "quartet-bench")) return *code;
  if (std::string problem = checkOptions(o); !problem.empty()) return fail(problem);
  const Overwrite overwrite = o.overwrite ? Overwrite::Yes : Overwrite::No;
  const std::vector<double> schedule =
      logSpacedCheckpoints(o.firstCheckpoint, o.time, o.checkpoints);

  try {
    const fs::path out(o.out);
    const fs::path csvPath = out / "results.csv", reportPath = out / "report.md";
    // Everything that can be refused is refused before the first run: outputs, then references.
    requireWritableDestination(csvPath, overwrite);
    requireWritableDestination(reportPath, overwrite);
    std::vector<BenchReference> references;
    for (const std::string& scene : o.scenes)
      references.push_back(
          loadBenchReference(o.references, scenePath(o, scene).stem().string(), o.width, o.height));

    std::vector<BenchRow> rows;
    for (std::size_t s = 0; s < o.scenes.size(); ++s) {
      const fs::path path = scenePath(o, o.scenes[s]);
      const std::string name = path.stem().string();
      Scene scene = loadGltfScene(path.string());
      std::vector<std::string> warnings = scene.warnings;
      const Camera camera = selectCamera(scene, "", &warnings);
      for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      const EmbreeBvh bvh(scene);
      for (const std::string& method : o.methods)
        for (int seed = 1; seed <= o.seeds; ++seed)
          benchmark(o, name, scene, bvh, camera, references[s], method, static_cast<uint64_t>(seed),
                    schedule, rows);
    }
    fs::create_directories(out);
    writeFileAtomically(csvPath, formatResultsCsv(rows), overwrite);
    writeFileAtomically(reportPath, formatBenchReport(rows), overwrite);
    std::printf("wrote %s (%zu rows), %s\n", csvPath.c_str(), rows.size(), reportPath.c_str());
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
