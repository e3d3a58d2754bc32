#pragma once
// quartet-render's own settings, declared like the session's (session/setting_table.h): its
// budget (exactly one of --spp, --iterations and --time, where the viewer has pause points) and
// how the PNG is tone-mapped. Their options, range checks and the keys they add to PREFIX.json's
// "settings" come from renderOptionTable().
#include <span>
#include <string>
#include <string_view>

#include "../environment_options.h"
#include "io/tonemap.h"
#include "session/setting_table.h"

namespace quartet {

struct RenderOptions {
  // The render's settings: quartet-render starts from the path tracer at 512².
  SessionSettings settings = [] {
    SessionSettings s;
    s.method = "pt";
    s.photon.width = 512;
    s.photon.height = 512;
    return s;
  }();
  std::string scene;
  int spp = 0;
  int iterations = 0;
  double time = 0.0;
  float exposure = 0.f;
  std::string tonemap = "clamp";
  // Where the outputs go and what is said: not settings of the image.
  std::string out;
  bool overwrite = false;
  bool quiet = false;
  EnvironmentOptions environment;
};

inline constexpr std::string_view kToneCurveWords[] = {"clamp", "aces"};

inline std::span<const SettingSpecOf<RenderOptions>> renderOptionTable() {
  using Spec = SettingSpecOf<RenderOptions>;
  // clang-format off
  static const Spec table[] = {
      {.key = "spp", .flag = "--spp", .label = "budget: samples per pixel",
       .help = "budget: samples per pixel (pt)", .min = 0, .max = kSettingUnbounded,
       .field = [](RenderOptions& o) -> SettingField { return &o.spp; }},
      {.key = "iterations", .flag = "--iterations", .label = "budget: iterations",
       .help = "budget: iterations (photon methods)", .min = 0, .max = kSettingUnbounded,
       .field = [](RenderOptions& o) -> SettingField { return &o.iterations; }},
      {.key = "time", .flag = "--time", .label = "budget: seconds",
       .help = "budget: seconds of rendering", .min = 0, .max = kSettingUnbounded,
       .field = [](RenderOptions& o) -> SettingField { return &o.time; }},
      {.key = "exposure", .flag = "--exposure", .label = "PNG exposure",
       .help = "PNG exposure in stops", .min = -64, .max = 64,
       .field = [](RenderOptions& o) -> SettingField { return &o.exposure; }},
      {.key = "tonemap", .flag = "--tonemap", .label = "PNG tone curve",
       .help = "PNG tone curve: clamp or aces",
       .word = {[](const RenderOptions& o) { return o.tonemap; },
                [](RenderOptions& o, std::string_view w) {
                  if (!parseToneCurve(std::string(w))) return false;
                  o.tonemap = std::string(w);
                  return true;
                }},
       .words = kToneCurveWords},
  };
  // clang-format on
  return table;
}

// The session's settings quartet-render offers: not the viewer's (its budgets are pause points,
// quartet-render's are the table above; snapshots and autosave).
inline bool renderOffersSetting(const SettingSpec& spec) {
  return spec.scope != SettingScope::Viewer && spec.key != "budgetIterations" &&
         spec.key != "budgetSeconds";
}

}  // namespace quartet
