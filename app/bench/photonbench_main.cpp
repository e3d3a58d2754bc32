// quartet-photonbench: light sub-paths per second and seconds per iteration of every photon
// method, per scene and thread count. All methods and thread counts of a scene run interleaved
// iteration by iteration (bench/throughput_probe.h), so that load from the other core
// hits all alike. The cost ratio compares a method's iteration with a uniform SPPM iteration at
// the same thread count that traces the same number of light paths; "lp" columns are the light
// passes alone (no camera pass, grid or film), with their rays and deposits per path.
#include <CLI/CLI.hpp>

#include "../cli_support.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "bench/throughput_probe.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

int main(int argc, char** argv) {
  using namespace quartet;
  std::vector<std::string> scenes{"assets/scenes/cornell-box.gltf", "assets/scenes/door-ajar.gltf"};
  std::vector<std::string> methods{"sppm", "rapt", "fourchain"};
  std::vector<int> threads{1, 2};
  int size = 256;
  InterleaveBudget budget;
  budget.maxRounds = 4;
  PhotonSettings base;
  CLI::App app{"quartet-photonbench: photon-method throughput (paths/s, s/iteration)"};
  app.add_option("--scenes", scenes)->delimiter(',')->capture_default_str();
  app.add_option("--methods", methods)->delimiter(',')->capture_default_str();
  app.add_option("--threads", threads)->delimiter(',')->capture_default_str();
  app.add_option("--size", size, "image width and height")->capture_default_str();
  app.add_option("--iterations", budget.maxRounds, "timed iterations (after one warm-up)")
      ->capture_default_str();
  app.add_option("--photons", base.photonsPerIteration, "M per iteration")->capture_default_str();
  if (std::optional<int> code = parseCommandLine(app, argc, argv, "quartet-photonbench"))
    return *code;
  if (budget.maxRounds < 1) return failWith("quartet-photonbench", "--iterations must be >= 1");
  for (int t : threads)
    if (t < 1 || t > 1024) return failWith("quartet-photonbench", "--threads must be in 1..1024");
  base.width = base.height = size;
  try {
    std::printf("%-32s %-16s %3s %12s %10s %10s %12s %10s %10s %12s %9s %9s\n", "scene", "method",
                "thr", "paths/iter", "s/iter", "cpu s/iter", "Mpaths/s", "per-path", "vs 1st thr",
                "lp Mpaths/s", "rays/path", "dep/path");
    for (const std::string& path : scenes) {
      const Scene scene = loadGltfScene(path);
      const EmbreeBvh bvh(scene);
      const Camera camera = selectCamera(scene, "", nullptr);
      std::vector<MethodProbe> probes;
      for (int t : threads)
        for (const std::string& m : methods) probes.push_back({m, t});
      const std::vector<MethodThroughput> results =
          measureMethodThroughput(scene, bvh, camera, base, probes, budget);
      std::map<int, double> sppmPerPath;
      std::map<std::string, double> firstRate;
      for (const MethodThroughput& r : results)
        if (r.probe.method == "sppm")
          sppmPerPath[r.probe.threads] = r.timing.wallSeconds / r.timing.count;
      for (const MethodThroughput& r : results) {
        const ProbeTiming& t = r.timing;
        const double steps = static_cast<double>(t.steps);
        const double rate = t.perWallSecond();
        if (!firstRate.count(r.probe.method)) firstRate[r.probe.method] = rate;
        const auto sppm = sppmPerPath.find(r.probe.threads);
        const double perPath =
            sppm != sppmPerPath.end() ? (t.wallSeconds / t.count) / sppm->second : 0.0;
        const LightPassTotals& lp = r.lightPass;
        const double lpPaths = static_cast<double>(std::max<uint64_t>(lp.paths, 1));
        std::printf(
            "%-32s %-16s %3d %12.0f %10.3f %10.3f %12.3f %10.2f %10.2f %12.3f %9.2f %9.2f\n",
            path.c_str(), r.probe.method.c_str(), r.probe.threads, t.count / steps,
            t.wallSeconds / steps, t.cpuSeconds / steps, rate * 1e-6, perPath,
            rate / firstRate[r.probe.method],
            lp.wallSeconds > 0.0 ? double(lp.paths) / lp.wallSeconds * 1e-6 : 0.0,
            double(lp.rays) / lpPaths, double(lp.deposits) / lpPaths);
      }
    }
  } catch (const std::exception& e) {
    return failWith("quartet-photonbench", e.what());
  }
  return 0;
}
