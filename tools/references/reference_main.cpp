// quartet-reference SCENE --method pt|sppm|rapt (--spp N | --iterations N) --width W --height H
// --out DIR Renders SCENE twice with independent seeds, writes DIR/NAME.exr (the mean of the two
// halves), DIR/NAME.png (a tone-mapped preview) and DIR/NAME.json (provenance and the error
// estimate).
//
// Error estimate: with halves a = t + e1, b = t + e2, e1 and e2 independent, zero-mean, of equal
// variance s², E[(a − b)²] = 2 s² and the mean m = (a + b) / 2 has E[(m − t)²] = s² / 2, so
// relMSE(mean) ≈ relMSE(a, b) / 4 (method.md §8 relMSE, with b² standing in for t² in the
// denominator). It measures variance only: an estimator's bias (SPPM's radius bias) is not in it.
#include <CLI/CLI.hpp>

#include "cli_support.h"
#include "environment_options.h"
#include "setting_options.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "integrator/progressive_integrator.h"
#include "io/exr_io.h"
#include "io/json_io.h"
#include "io/png_io.h"
#include "metrics/error_metrics.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"

namespace {

using namespace quartet;
using Clock = std::chrono::steady_clock;

struct Options {
  // The render's settings (session/setting_table.h), from the path tracer at the bench's 128²
  // with M = 10^6 light paths per iteration; the seed is each half's own.
  SessionSettings settings = [] {
    SessionSettings s;
    s.method = "pt";
    s.photon.width = s.photon.height = 128;
    s.photon.photonsPerIteration = 1000000;
    return s;
  }();
  std::string scene;
  int spp = 0;
  int iterations = 0;
  std::string out;
  bool overwrite = false;
  EnvironmentOptions environment;
};

// quartet-reference's own budget, declared like the session's settings (session/setting_table.h):
// its options, range checks and the JSON keys come from this table.
std::span<const SettingSpecOf<Options>> referenceOptionTable() {
  using Spec = SettingSpecOf<Options>;
  // clang-format off
  static const Spec table[] = {
      {.key = "sppPerHalf", .flag = "--spp", .label = "samples per pixel per half",
       .help = "samples per pixel per half (pt)", .min = 0, .max = kSettingUnbounded,
       .field = [](Options& o) -> SettingField { return &o.spp; }},
      {.key = "iterationsPerHalf", .flag = "--iterations", .label = "iterations per half",
       .help = "iterations per half (sppm, rapt)", .min = 0, .max = kSettingUnbounded,
       .field = [](Options& o) -> SettingField { return &o.iterations; }},
  };
  // clang-format on
  return table;
}

struct Half {
  std::vector<float> rgb;
  double seconds = 0.0;
  uint64_t dropped = 0;
};

Half renderHalf(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera, const Options& o,
                uint64_t seed) {
  Half half;
  const auto t0 = Clock::now();
  PhotonSettings s = o.settings.photon;
  s.seed = seed;
  s.chainImages = false;
  const std::unique_ptr<ProgressiveIntegrator> run =
      makeIntegrator(scene, bvh, camera, o.settings.method, s);
  const int steps = o.settings.pathTracer() ? o.spp : o.iterations;
  for (int i = 0; i < steps; ++i) run->step();
  half.rgb = run->radiance();
  half.dropped = run->progressiveStats().droppedNonFinite;
  half.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return half;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "quartet-reference: a reference image as the mean of two independent halves, with the\n"
      "relMSE left in it estimated from their difference (written to DIR/NAME.json)."};
  app.add_option("scene", o.scene, "glTF scene")->required();
  addSettingOptions(app, referenceOptionTable(), o);
  // pt (path tracer), sppm (uniform SPPM, for caustics) or rapt (visibility chain, for light that
  // reaches the camera through a gap), at the settings the bench's methods share by default.
  addSettingOptions(app, o.settings, [](const SettingSpec& spec) {
    for (std::string_view key :
         {"method", "width", "height", "maxDepth", "threads", "photonsPerIteration"})
      if (spec.key == key) return true;
    return false;
  });
  app.add_option("--out", o.out, "output directory")->required();
  addEnvironmentOptions(app, o.environment);
  app.add_flag("--overwrite", o.overwrite, "replace an existing reference");
  if (auto code = parseCommandLine(app, argc, argv, "quartet-reference")) return *code;
  const std::string& method = o.settings.method;
  if (method != "pt" && method != "sppm" && method != "rapt")
    return failWith("quartet-reference", "--method must be pt, sppm or rapt, not '" + method + "'");
  if (std::string problem = checkSettingRanges(referenceOptionTable(), o); !problem.empty())
    return failWith("quartet-reference", problem);
  if ((method == "pt") != (o.spp > 0) || (method != "pt") != (o.iterations > 0))
    return failWith("quartet-reference",
                    "pt takes --spp N, sppm and rapt take --iterations N (N > 0)");
  o.settings.scenePath = o.scene;
  o.settings.environment = o.environment.settings();
  if (std::string problem = validateSessionSettings(o.settings); !problem.empty())
    return failWith("quartet-reference", problem);

  try {
    const std::string name = std::filesystem::path(o.scene).stem().string();
    const std::filesystem::path base = std::filesystem::path(o.out) / name;
    const Overwrite overwrite = o.overwrite ? Overwrite::Yes : Overwrite::No;
    std::filesystem::create_directories(o.out);
    for (const char* ext : {".exr", ".png", ".json"}) {
      std::filesystem::path p = base;
      requireWritableDestination(p += ext, overwrite);
    }
    const Scene scene = loadGltfScene(o.scene, o.environment.settings());
    std::vector<std::string> warnings = scene.warnings;
    const Camera camera = selectCamera(scene, "", &warnings);
    const EmbreeBvh bvh(scene);
    const Half a = renderHalf(scene, bvh, camera, o, 1);
    const Half b = renderHalf(scene, bvh, camera, o, 2);
    Image mean{o.settings.photon.width, o.settings.photon.height, std::vector<float>(a.rgb.size())};
    for (size_t i = 0; i < a.rgb.size(); ++i) mean.rgb[i] = 0.5f * (a.rgb[i] + b.rgb[i]);
    const ErrorMetrics halves = computeErrorMetrics(a.rgb, b.rgb);

    nlohmann::json j;
    j["scene"] = std::filesystem::path(o.scene).filename().string();
    j["method"] = method;
    j["settings"] = settingsJson(o.settings);  // seed: the halves' below
    j["seeds"] = {1, 2};
    if (method == "pt")
      j["sppPerHalf"] = o.spp;
    else
      j["iterationsPerHalf"] = o.iterations;
    j["secondsPerHalf"] = {a.seconds, b.seconds};
    j["droppedNonFinite"] = a.dropped + b.dropped;
    j["relMseBetweenHalves"] = halves.relMse;
    j["estimatedRelMse"] = halves.relMse / 4.0;  // see the derivation at the top of this file
    j["rmseBetweenHalves"] = halves.rmse;
    j["meanValue"] = (halves.meanImage + halves.meanReference) / 2.0;
    j["warnings"] = warnings;
    j["rebuild"] = "tools/make_references.sh";

    std::filesystem::path exr = base, png = base, json = base;
    writeExr(exr += ".exr", mean, overwrite);
    writePng(png += ".png", mean, DisplayTransform{}, overwrite);
    writeJson(json += ".json", j, overwrite);
    std::printf("%s: %s, relMSE between halves %.3g (estimated relMSE of the mean %.3g), %.0f s\n",
                exr.c_str(), method.c_str(), halves.relMse, halves.relMse / 4.0,
                a.seconds + b.seconds);
  } catch (const std::exception& e) {
    return failWith("quartet-reference", e.what());
  }
  return 0;
}
