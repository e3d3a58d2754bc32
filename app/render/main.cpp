// quartet-render: headless rendering. SCENE + method + budget → PREFIX.exr/.png/.json.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "integrator/path_tracer.h"
#include "io/output_set.h"
#include "progress.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace {

using namespace quartet;
using Clock = std::chrono::steady_clock;

std::atomic<bool> gInterrupted{false};
void onInterrupt(int) { gInterrupted = true; }

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Options {
  std::string scene;
  std::string method = "pt";
  int spp = 0;
  double time = 0.0;
  int width = 512, height = 512;
  uint64_t seed = 1;
  int threads = 0;
  int maxDepth = 16;
  std::string camera;
  std::string out;
  float exposure = 0.f;
  std::string tonemap = "clamp";
  bool overwrite = false;
  bool quiet = false;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "quartet-render: %s\n", message.c_str());
  return 2;
}

// Settings no render can honour, checked before any work is done.
std::string checkSettings(const Options& o) {
  if (o.method != "pt") return "unknown method '" + o.method + "' (available: pt)";
  if ((o.spp > 0) == (o.time > 0.0)) return "give exactly one budget: --spp N or --time S";
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384)
    return "image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside 1..16384";
  if (o.maxDepth < 0 || o.maxDepth > 1024) return "--max-depth must be in 0..1024";
  if (o.threads < 0 || o.threads > 1024) return "--threads must be in 0..1024 (0 = all cores)";
  if (!std::isfinite(o.exposure) || std::fabs(o.exposure) > 64.f) return "--exposure must be a finite number of stops in -64..64";
  if (!parseToneCurve(o.tonemap)) return "unknown --tonemap '" + o.tonemap + "' (clamp, aces)";
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"quartet-render: renders a glTF scene headless and writes PREFIX.exr (linear float RGB),\n"
               "PREFIX.png (tone-mapped sRGB) and PREFIX.json (scene, effects, settings, timings, statistics)."};
  app.add_option("scene", o.scene, "glTF 2.0 scene (.gltf or .glb)")->required();
  app.add_option("--method", o.method, "rendering method: pt (reference path tracer)")->capture_default_str();
  auto* spp = app.add_option("--spp", o.spp, "budget: samples per pixel (pt)");
  auto* time = app.add_option("--time", o.time, "budget: seconds of rendering");
  spp->excludes(time);
  app.add_option("--width", o.width, "image width in pixels")->capture_default_str();
  app.add_option("--height", o.height, "image height in pixels")->capture_default_str();
  app.add_option("--seed", o.seed, "random seed; same seed and settings give the same image")->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads, 0 = all cores")->capture_default_str();
  app.add_option("--max-depth", o.maxDepth, "maximum scattering events per path (1 = direct light only)")->capture_default_str();
  app.add_option("--camera", o.camera, "glTF camera by index or name (default: the first)");
  app.add_option("--out", o.out, "output prefix: writes PREFIX.exr, PREFIX.png, PREFIX.json")->required();
  app.add_option("--exposure", o.exposure, "PNG exposure in stops")->capture_default_str();
  app.add_option("--tonemap", o.tonemap, "PNG tone curve: clamp or aces")->capture_default_str();
  app.add_flag("--overwrite", o.overwrite, "replace existing output files (default: refuse)");
  app.add_flag("--quiet", o.quiet, "no progress output");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)");
  }
  if (std::string problem = checkSettings(o); !problem.empty()) return fail(problem);
  const Overwrite overwrite = o.overwrite ? Overwrite::Yes : Overwrite::No;

  try {
    // Refuse before rendering, not after minutes of work.
    for (const char* ext : {".exr", ".png", ".json"}) requireWritableDestination(o.out + ext, overwrite);
    const auto t0 = Clock::now();
    Scene scene = loadGltfScene(o.scene);
    const double loadSeconds = secondsSince(t0);
    std::vector<std::string> warnings = scene.warnings;
    const Camera camera = selectCamera(scene, o.camera, &warnings);
    for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!o.quiet) std::fprintf(stderr, "scene: %s (%zu triangles, %zu lights; effects: %s)\n", o.scene.c_str(),
                               scene.triangles.size(), scene.lights.size(), scene.effects.describe().c_str());

    const auto t1 = Clock::now();
    EmbreeBvh bvh(scene);
    const double bvhSeconds = secondsSince(t1);

    PathTracerSettings ps;
    ps.width = o.width;
    ps.height = o.height;
    ps.maxDepth = o.maxDepth;
    ps.seed = o.seed;
    ps.threads = o.threads;
    PathTracer tracer(scene, bvh, camera, ps);

    std::signal(SIGINT, onInterrupt);
    const bool byTime = o.time > 0.0;
    ProgressReporter progress(byTime ? o.time : o.spp, byTime, "spp");
    const auto t2 = Clock::now();
    while (!gInterrupted) {
      const double elapsed = secondsSince(t2);
      if (byTime ? elapsed >= o.time : tracer.film().samplesPerPixel() >= static_cast<uint64_t>(o.spp)) break;
      tracer.renderPass();
      const double now = secondsSince(t2);
      if (!o.quiet)
        progress.update(static_cast<double>(tracer.film().samplesPerPixel()), now,
                        static_cast<double>(tracer.stats().samples) / now * 1e-6, "Msamples/s");
    }
    const double renderSeconds = secondsSince(t2);
    if (!o.quiet) progress.finish();
    if (gInterrupted) std::fprintf(stderr, "interrupted: writing the image reached so far\n");

    Image image{o.width, o.height, tracer.film().meanRgb()};
    const PathTracerStats& st = tracer.stats();
    nlohmann::json j;
    j["quartet"] = "0.1";
    j["scene"] = o.scene;
    j["camera"] = camera.name;
    j["effects"] = scene.effects.names();
    j["ignoredExtensions"] = scene.effects.ignoredExtensions;
    j["warnings"] = warnings;
    j["settings"] = {{"method", o.method}, {"width", o.width}, {"height", o.height}, {"spp", o.spp},
                     {"time", o.time}, {"seed", o.seed}, {"threads", o.threads}, {"maxDepth", o.maxDepth},
                     {"exposure", o.exposure}, {"tonemap", o.tonemap}};
    j["timings"] = {{"loadSeconds", loadSeconds}, {"bvhSeconds", bvhSeconds}, {"renderSeconds", renderSeconds}};
    j["stats"] = {{"samplesPerPixel", tracer.film().samplesPerPixel()}, {"samples", st.samples},
                  {"rays", st.rays}, {"shadowRays", st.shadowRays},
                  {"raysPerSecond", static_cast<double>(st.rays + st.shadowRays) / std::max(st.seconds, 1e-9)},
                  {"droppedNonFinite", st.droppedNonFinite}, {"interrupted", gInterrupted.load()}};
    const OutputSet paths = writeOutputs(o.out, image, j, o.exposure, overwrite, *parseToneCurve(o.tonemap));
    if (st.droppedNonFinite > 0)
      std::fprintf(stderr, "warning: %llu non-finite samples were dropped\n",
                   static_cast<unsigned long long>(st.droppedNonFinite));
    std::printf("wrote %s, %s, %s (%llu spp in %.2fs)\n", paths.exr.c_str(), paths.png.c_str(), paths.json.c_str(),
                static_cast<unsigned long long>(tracer.film().samplesPerPixel()), renderSeconds);
    return gInterrupted ? 130 : 0;
  } catch (const SceneError& e) {
    return fail(e.what());
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
