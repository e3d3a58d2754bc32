// quartet-raybench: path-tracer rays per second per core against a raw Embree rtcIntersect1
// loop over the same scene, in one run (bench/throughput_probe.h measures; quartet-bench
// puts the same figures in its report).
#include <CLI/CLI.hpp>

#include "../cli_support.h"

#include <cstdio>

#include "bench/throughput_probe.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

int main(int argc, char** argv) {
  using namespace quartet;
  std::string scenePath = "assets/scenes/cornell-box.gltf";
  RayProbeSettings s;
  s.budget.maxRounds = 8;
  CLI::App app{
      "quartet-raybench: path-tracer rays/s per core against a raw Embree rtcIntersect1 loop"};
  app.add_option("scene", scenePath, "glTF scene")->capture_default_str();
  app.add_option("--width", s.width)->capture_default_str();
  app.add_option("--height", s.height)->capture_default_str();
  app.add_option("--passes", s.budget.maxRounds, "samples per pixel for each side")
      ->capture_default_str();
  app.add_option("--bounces", s.bounces, "diffuse bounces of the raw loop")->capture_default_str();
  if (std::optional<int> code = parseCommandLine(app, argc, argv, "quartet-raybench")) return *code;
  if (s.budget.maxRounds < 1) return failWith("quartet-raybench", "--passes must be at least 1");
  try {
    const Scene scene = loadGltfScene(scenePath);
    const Camera camera = selectCamera(scene, "", nullptr);
    const EmbreeBvh bvh(scene);
    const RayThroughput r = measureRayThroughput(scene, bvh, camera, s);
    const auto line = [](const char* what, const ProbeTiming& t) {
      std::printf("%-34s: %10llu rays  %.3f s cpu  %.3f s wall  %.2f Mrays/s per core\n", what,
                  static_cast<unsigned long long>(t.count), t.cpuSeconds, t.wallSeconds,
                  t.perCpuSecond() * 1e-6);
    };
    std::printf("scene %s, %dx%d, %d passes after one warm-up, 1 thread, interleaved\n",
                scenePath.c_str(), s.width, s.height, s.budget.maxRounds);
    std::printf("effects: %s\n", scene.effects.describe().c_str());
    line("raw rtcIntersect1 loop", r.rawEmbree);
    line("path tracer (NEE+MIS), scene kernel", r.pathTracer);
    line("path tracer, kernel for all effects", r.genericKernel);
    std::printf("path tracer / raw                 : %.2f\n",
                r.pathTracer.perCpuSecond() / r.rawEmbree.perCpuSecond());
    std::printf("specialized / generic time per ray: %.3f\n",
                r.genericKernel.perCpuSecond() / r.pathTracer.perCpuSecond());
  } catch (const std::exception& e) {
    return failWith("quartet-raybench", e.what());
  }
  return 0;
}
