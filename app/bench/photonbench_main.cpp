// quartet-photonbench: light sub-paths per second and seconds per iteration of every photon
// method, per scene and thread count, in one run (interleaved by method so that load from the
// other core hits all alike). The cost ratio compares a method's iteration with a uniform SPPM
// iteration that traces the same number of light paths.
#include <CLI/CLI.hpp>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>

#include "bench_clock.h"
#include "integrator/photon_integrator.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace {

using namespace quartet;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenes = "assets/scenes/cornell-box.gltf,assets/scenes/door-ajar.gltf";
  std::string methods = "sppm,rapt,fourchain";
  std::string threads = "1,2";
  int size = 256, iterations = 4;
  uint64_t photons = 100000;
  CLI::App app{"quartet-photonbench: photon-method throughput (paths/s, s/iteration)"};
  app.add_option("--scenes", scenes)->capture_default_str();
  app.add_option("--methods", methods)->capture_default_str();
  app.add_option("--threads", threads)->capture_default_str();
  app.add_option("--size", size, "image width and height")->capture_default_str();
  app.add_option("--iterations", iterations, "timed iterations (after one warm-up)")->capture_default_str();
  app.add_option("--photons", photons, "M per iteration")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::printf("%-32s %-16s %3s %12s %10s %10s %12s %10s %10s\n", "scene", "method", "thr", "paths/iter", "s/iter",
                "cpu s/iter", "Mpaths/s", "per-path", "vs 1 thr");
    for (const std::string& path : split(scenes)) {
      Scene scene = loadGltfScene(path);
      EmbreeBvh bvh(scene);
      const Camera camera = selectCamera(scene, "", nullptr);
      std::map<std::string, double> oneThreadRate;
      for (const std::string& t : split(threads)) {
        const std::vector<std::string> ms = split(methods);
        std::vector<std::unique_ptr<PhotonIntegrator>> runs;
        for (const std::string& m : ms) {
          PhotonSettings s;
          s.method = m;
          s.width = s.height = size;
          s.threads = std::stoi(t);
          s.photonsPerIteration = photons;
          runs.push_back(std::make_unique<PhotonIntegrator>(scene, bvh, camera, s));
          runs.back()->runIteration();  // warm-up: seeding and first-iteration allocations
        }
        std::vector<double> wall(ms.size(), 0.0), cpu(ms.size(), 0.0);
        std::vector<uint64_t> paths(ms.size(), 0);
        for (int i = 0; i < iterations; ++i)
          for (size_t k = 0; k < ms.size(); ++k) {
            const uint64_t before = runs[k]->stats().lightPaths;
            const auto w0 = std::chrono::steady_clock::now();
            const double c0 = cpuSeconds();
            runs[k]->runIteration();
            wall[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            cpu[k] += cpuSeconds() - c0;
            paths[k] += runs[k]->stats().lightPaths - before;
          }
        double sppmPerPath = 0.0;
        for (size_t k = 0; k < ms.size(); ++k)
          if (ms[k] == "sppm") sppmPerPath = wall[k] / paths[k];
        for (size_t k = 0; k < ms.size(); ++k) {
          const double rate = paths[k] / wall[k];
          if (t == "1") oneThreadRate[ms[k]] = rate;
          const double perPath = sppmPerPath > 0 ? (wall[k] / paths[k]) / sppmPerPath : 0.0;
          const double scaling = oneThreadRate.count(ms[k]) ? rate / oneThreadRate[ms[k]] : 0.0;
          std::printf("%-32s %-16s %3s %12.0f %10.3f %10.3f %12.3f %10.2f %10.2f\n", path.c_str(), ms[k].c_str(),
                      t.c_str(), double(paths[k]) / iterations, wall[k] / iterations, cpu[k] / iterations, rate * 1e-6,
                      perPath, scaling);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-photonbench: %s\n", e.what());
    return 2;
  }
  return 0;
}
