// quartet-render: headless rendering. SCENE + method + budget → PREFIX.exr/.png/.json.
#include <CLI/CLI.hpp>

#include "../cli_support.h"
#include "../environment_options.h"
#include "../setting_options.h"

#include <sys/resource.h>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "integrator/photon_stats.h"
#include "integrator/progressive_integrator.h"
#include "integrator/render_memory.h"
#include "io/output_set.h"
#include "progress.h"
#include "render_options.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/environment_json.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace {

using namespace quartet;
using Clock = std::chrono::steady_clock;

std::atomic<bool> gInterrupted{false};
void onInterrupt(int) {
  gInterrupted = true;
}

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

using Options = RenderOptions;

int fail(const std::string& message) {
  return quartet::failWith("quartet-render", message);
}

RenderFootprint footprintOf(const Options& o) {
  const SessionSettings& s = o.settings;
  return {s.pathTracer(), s.photon.width, s.photon.height, s.photon.threads, false};
}

// Settings no render can honour, checked before any work is done: quartet-render's own by their
// table's ranges and the budget's one rule, every setting by validateSessionSettings, as the viewer
// checks them.
std::string checkSettings(Options& o) {
  SessionSettings& s = o.settings;
  const bool pt = s.pathTracer();
  if (std::string problem = checkSettingRanges(renderOptionTable(), o); !problem.empty())
    return problem;
  const int budgets = (o.spp > 0) + (o.iterations > 0) + (o.time > 0.0);
  if (budgets != 1)
    return pt ? "give exactly one budget: --spp N or --time S"
              : "give exactly one budget: --iterations N or --time S";
  if (pt && o.iterations > 0)
    return "--iterations is for photon methods; the path tracer takes --spp";
  if (!pt && o.spp > 0) return "--spp is for the path tracer; photon methods take --iterations";
  s.budgetIterations = static_cast<uint64_t>(pt ? o.spp : o.iterations);
  s.budgetSeconds = o.time;
  s.scenePath = o.scene;
  s.environment = o.environment.settings();
  // Includes the memory check, refused here, before the scene loads, rather than by the OOM
  // killer minutes into the render.
  return validateSessionSettings(s);
}

// Steps until the budget (steps or seconds) is spent or Ctrl+C, showing progress; returns the
// seconds it rendered. Ctrl+C also cancels an iteration in flight (IterationControl), so a long
// one does not hold the process for its remaining time.
double renderToBudget(ProgressiveIntegrator& run, const Options& o) {
  const bool pt = o.settings.pathTracer();
  const uint64_t stepBudget =
      pt ? static_cast<uint64_t>(o.spp) : static_cast<uint64_t>(o.iterations);
  const bool byTime = o.time > 0.0;
  ProgressReporter progress(byTime ? o.time : static_cast<double>(stepBudget), byTime,
                            pt ? "spp" : "iterations");
  IterationControl control;
  control.cancel = &gInterrupted;
  const auto start = Clock::now();
  while (!gInterrupted) {
    if (byTime ? secondsSince(start) >= o.time : run.progressiveStats().iterations >= stepBudget)
      break;
    if (!run.step(&control)) break;
    const double now = secondsSince(start);
    if (!o.quiet) {
      const ProgressiveStats st = run.progressiveStats();
      progress.update(double(st.iterations), now, double(st.paths) / now * 1e-6,
                      pt ? "Msamples/s" : "Mpaths/s");
    }
  }
  if (!o.quiet) progress.finish();
  return secondsSince(start);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "quartet-render: renders a glTF scene headless and writes PREFIX.exr (linear float RGB),\n"
      "PREFIX.png (tone-mapped sRGB) and PREFIX.json (scene, effects, settings, timings, "
      "statistics)."};
  app.add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
  addSettingOptions(app, renderOptionTable(), o);
  addSettingOptions(app, o.settings, renderOffersSetting);
  app.add_option("--out", o.out, "output prefix: writes PREFIX.exr, PREFIX.png, PREFIX.json")
      ->required();
  app.add_flag("--overwrite", o.overwrite, "replace existing output files (default: refuse)");
  app.add_flag("--quiet", o.quiet, "no progress output");
  addEnvironmentOptions(app, o.environment);
  if (std::optional<int> code = quartet::parseCommandLine(app, argc, argv, "quartet-render"))
    return *code;
  if (std::string problem = checkSettings(o); !problem.empty()) return fail(problem);
  const Overwrite overwrite = o.overwrite ? Overwrite::Yes : Overwrite::No;

  try {
    // Refuse before rendering, not after minutes of work.
    for (const char* ext : {".exr", ".png", ".json"})
      requireWritableDestination(o.out + ext, overwrite);
    const auto t0 = Clock::now();
    Scene scene = loadGltfScene(o.scene, o.environment.settings());
    const double loadSeconds = secondsSince(t0);
    std::vector<std::string> warnings = scene.warnings;
    const Camera camera = selectCamera(scene, o.settings.cameraSpec, &warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!o.quiet)
      std::fprintf(stderr,
                   "scene: %s (%zu triangles stored, %llu drawn by %zu instances, %zu lights; "
                   "effects: %s)\n",
                   o.scene.c_str(), scene.triangles.size(),
                   static_cast<unsigned long long>(scene.drawnTriangleCount()),
                   scene.instances.size(), scene.lights.size(), scene.effects.describe().c_str());

    const auto t1 = Clock::now();
    EmbreeBvh bvh(scene);
    const double bvhSeconds = secondsSince(t1);
    scene.loadPhases.push_back({"BVH", bvh.buildSeconds()});
    if (!o.quiet) std::fprintf(stderr, "load: %s\n", describeLoadPhases(scene.loadPhases).c_str());

    // One progressive loop for every method (integrator/progressive_integrator.h): a step is a
    // path-tracer pass (1 spp) or a photon iteration.
    o.settings.photon.chainImages = false;  // nothing here shows them
    const std::unique_ptr<ProgressiveIntegrator> run =
        makeIntegrator(scene, bvh, camera, o.settings.method, o.settings.photon);
    std::signal(SIGINT, onInterrupt);
    const double renderSeconds = renderToBudget(*run, o);
    if (gInterrupted) std::fprintf(stderr, "interrupted: writing the image reached so far\n");

    run->releaseWorkingMemory();  // the images need the film alone
    Image image{o.settings.photon.width, o.settings.photon.height, run->radiance()};
    nlohmann::json j;
    j["quartet"] = "0.1";
    j["scene"] = o.scene;
    j["camera"] = camera.name;
    j["effects"] = scene.effects.names();
    j["lightUnits"] = kLightUnitsNote;
    j["environment"] = environmentJson(o.environment.settings());
    j["ignoredExtensions"] = scene.effects.ignoredExtensions;
    j["warnings"] = warnings;
    j["settings"] = settingsJson(o.settings);
    j["settings"].update(settingsJsonOf(renderOptionTable(), o));
    j["timings"] = {
        {"loadSeconds", loadSeconds}, {"bvhSeconds", bvhSeconds}, {"renderSeconds", renderSeconds}};
    for (const LoadPhaseTime& p : scene.loadPhases) j["timings"]["loadPhases"][p.name] = p.seconds;
    j["geometry"] = {{"storedTriangles", scene.triangles.size()},
                     {"drawnTriangles", scene.drawnTriangleCount()},
                     {"instances", scene.instances.size()}};
    // The process's peak resident set so far (ru_maxrss, KiB on Linux): scene, BVH and render
    // state, before the image encoders run. quartet-bench runs one short render per size to chart
    // memory against resolution, since a process's peak never falls.
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    j["memory"] = {
        {"peakRssBytes", static_cast<uint64_t>(usage.ru_maxrss) * 1024u},
        {"estimatedPeakBytes", static_cast<uint64_t>(estimatePeakBytes(footprintOf(o)))}};
    const ProgressiveStats st = run->progressiveStats();
    j["stats"] = run->statsJson();
    if (st.photon && !st.photon->visiblePathFound)
      std::fprintf(
          stderr,
          "warning: no visible light path found: photon methods saw no light reach the camera\n");
    j["stats"]["interrupted"] = gInterrupted.load();
    const OutputSet paths =
        writeOutputs(o.out, image, j, o.exposure, overwrite, *parseToneCurve(o.tonemap));
    if (st.droppedNonFinite > 0)
      std::fprintf(stderr, "warning: %llu non-finite contributions were dropped\n",
                   static_cast<unsigned long long>(st.droppedNonFinite));
    std::printf("wrote %s, %s, %s (%llu %s in %.2fs)\n", paths.exr.c_str(), paths.png.c_str(),
                paths.json.c_str(), static_cast<unsigned long long>(st.iterations),
                o.settings.pathTracer() ? "spp" : "iterations", renderSeconds);
    return gInterrupted ? 130 : 0;
  } catch (const SceneError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
