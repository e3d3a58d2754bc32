#include "session/setting_table.h"

#include <array>
#include <cstdio>

#include "integrator/render_methods.h"
#include "sampling/path_depth.h"
#include "scene/environment_json.h"

namespace quartet {
namespace {

constexpr double kUnbounded = kSettingUnbounded;

constexpr std::array<std::string_view, std::size(kRenderMethods)> methodWords() {
  std::array<std::string_view, std::size(kRenderMethods)> w{};
  for (size_t i = 0; i < std::size(kRenderMethods); ++i) w[i] = kRenderMethods[i].name;
  return w;
}
constexpr auto kMethodWords = methodWords();
constexpr std::array<std::string_view, 2> kDirectWords = {"nee", "photons"};
// "default": the method's own heuristic (photon_methods.h).
constexpr std::array<std::string_view, 4> kMisWords = {"default", "power", "balance", "off"};

// clang-format off
const SettingSpec kSettings[] = {
    // Every method.
    {.key = "method", .flag = "--method", .label = "method",
     .help = "pt (reference path tracer), sppm (uniform SPPM), rapt (L0+L1), fourchain (the seed: "
             "L0-L3 replica exchange), ablations l0l3, l0l1l3, fourchain-nomis",
     .tier = EditTier::Estimator, .scope = SettingScope::Every,
     .word = {[](const SessionSettings& s) { return s.method; },
              [](SessionSettings& s, std::string_view w) {
                if (!findRenderMethod(w)) return false;
                s.method = std::string(w);
                return true;
              }},
     .words = kMethodWords, .settingsRow = false},
    {.key = "width", .flag = "--width", .label = "width", .help = "image width in pixels",
     .tier = EditTier::Scene, .scope = SettingScope::Every, .min = 1, .max = 16384,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.width; }, .dragSpeed = 2.f},
    {.key = "height", .flag = "--height", .label = "height", .help = "image height in pixels",
     .tier = EditTier::Scene, .scope = SettingScope::Every, .min = 1, .max = 16384,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.height; }, .dragSpeed = 2.f},
    {.key = "camera", .flag = "--camera", .label = "camera",
     .help = "glTF camera by index or name (empty: the first)",
     .tier = EditTier::Scene, .scope = SettingScope::Every,
     .field = [](SessionSettings& s) -> SettingField { return &s.cameraSpec; }},
    {.key = "seed", .flag = "--seed", .label = "seed",
     .help = "random seed; same seed and settings give the same image",
     .tier = EditTier::Estimator, .scope = SettingScope::Every, .min = 0, .max = 1.8446744073709552e19,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.seed; }},
    {.key = "threads", .flag = "--threads", .label = "threads",
     .help = "worker threads, 0 = all cores",
     .tier = EditTier::Estimator, .scope = SettingScope::Every, .min = 0, .max = 1024,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.threads; }, .dragSpeed = 0.1f,
     .zeroMeans = "all cores"},
    {.key = "maxDepth", .flag = "--max-depth", .label = "max depth",
     .help = "maximum scattering events per path (1 = direct light only)",
     .tier = EditTier::Estimator, .scope = SettingScope::Every, .min = 1, .max = kMaxDepthLimit,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.maxDepth; }, .dragSpeed = 0.2f},
    {.key = "budgetIterations", .flag = "--iterations", .label = "budget: iterations",
     .help = "budget: iterations (photon methods) or samples per pixel (pt); 0 = none",
     .tier = EditTier::Display, .scope = SettingScope::Every, .min = 0, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.budgetIterations; }, .settingsRow = false},
    {.key = "budgetSeconds", .flag = "--time", .label = "budget: seconds",
     .help = "budget: seconds of rendering; 0 = none",
     .tier = EditTier::Display, .scope = SettingScope::Every, .min = 0, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.budgetSeconds; }, .settingsRow = false},

    // Photon methods. M: one name in code (photonsPerIteration), CLI (--photons) and docs.
    {.key = "photonsPerIteration", .flag = "--photons", .label = "light paths M",
     .help = "M: light paths traced per iteration, all chains and replica sets together",
     .tier = EditTier::Proposal, .scope = SettingScope::Photon, .min = 1, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.photonsPerIteration; },
     .dragSpeed = 1000.f},
    {.key = "targetAcceptance", .flag = "--target-acceptance", .label = "target acceptance",
     .help = "adaptive mutation size's target acceptance (seed code: 0.5)",
     .tier = EditTier::Proposal, .scope = SettingScope::Photon, .min = 0, .max = 1,
     .minOpen = true, .maxOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.targetAcceptance; },
     .dragSpeed = 0.002f},
    {.key = "mutationMin", .flag = "--mutation-min", .label = "mutation min",
     .help = "smallest mutation size", .tier = EditTier::Proposal, .scope = SettingScope::Photon,
     .min = 0, .max = 1, .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.minMutation; },
     .dragSpeed = 1e-4f, .logarithmic = true},
    {.key = "mutationMax", .flag = "--mutation-max", .label = "mutation max",
     .help = "largest mutation size", .tier = EditTier::Proposal, .scope = SettingScope::Photon,
     .min = 0, .max = 1, .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.maxMutation; },
     .dragSpeed = 1e-4f, .logarithmic = true},
    {.key = "exchangeInterval", .flag = "--exchange-interval", .label = "exchange every rounds",
     .help = "replica exchanges every N rounds (seed Alg. 1: 1)",
     .tier = EditTier::Proposal, .scope = SettingScope::Photon, .min = 1, .max = 1e9,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.exchangeInterval; },
     .dragSpeed = 0.2f},
    {.key = "alpha", .flag = "--alpha", .label = "radius alpha",
     .help = "SPPM radius reduction alpha in (0,1)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = 1,
     .minOpen = true, .maxOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.alpha; }, .dragSpeed = 0.005f},
    {.key = "radiusScale", .flag = "--radius-scale", .label = "initial radius scale",
     .help = "initial radius = scale x pixel footprint (0: chosen by a uniform probe so the median "
             "point expects --photons-per-point photons per iteration)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.radiusScale; },
     .dragSpeed = 0.01f, .zeroMeans = "auto"},
    {.key = "photonsPerPoint", .flag = "--photons-per-point", .label = "photons per point (auto radius)",
     .help = "automatic initial radius: expected uniform photons per iteration at the median point",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = kUnbounded,
     .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.photonsPerPoint; },
     .dragSpeed = 0.05f},
    {.key = "direct", .flag = "--direct", .label = "direct light",
     .help = "direct light at measurement points: nee (next-event estimation) or photons",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon,
     .word = {[](const SessionSettings& s) {
                return std::string(s.photon.direct == DirectLight::NextEvent ? "nee" : "photons");
              },
              [](SessionSettings& s, std::string_view w) {
                if (w != "nee" && w != "photons") return false;
                s.photon.direct = w == "nee" ? DirectLight::NextEvent : DirectLight::Photons;
                return true;
              }},
     .words = kDirectWords},
    {.key = "directSamples", .flag = "--direct-samples", .label = "direct samples",
     .help = "NEE light samples per point per iteration (0: shadow rays about a tenth of the light "
             "pass's path vertices)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = 4096,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.directSamples; },
     .dragSpeed = 0.1f, .zeroMeans = "auto"},
    {.key = "mutationInitial", .flag = "--mutation-initial", .label = "initial mutation",
     .help = "initial mutation size (within the mutation bounds)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = 1, .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.initialMutation; },
     .dragSpeed = 1e-3f},
    {.key = "mis", .flag = "--mis", .label = "chain MIS",
     .help = "chain MIS heuristic: default (the method's), power, balance or off",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon,
     .word = {[](const SessionSettings& s) {
                const auto& m = s.photon.mis;
                return std::string(!m ? "default"
                                   : *m == MisHeuristic::Power   ? "power"
                                   : *m == MisHeuristic::Balance ? "balance"
                                                                 : "off");
              },
              [](SessionSettings& s, std::string_view w) {
                if (w == "default") s.photon.mis.reset();
                else if (w == "power") s.photon.mis = MisHeuristic::Power;
                else if (w == "balance") s.photon.mis = MisHeuristic::Balance;
                else if (w == "off") s.photon.mis = MisHeuristic::Off;
                else return false;
                return true;
              }},
     .words = kMisWords},
    {.key = "lazySplat", .flag = "--lazy-splat", .offFlag = "--eager-splat", .label = "lazy splat",
     .help = "splat a state's expected-value weights once, when it leaves (the default: the same "
             "sums as --eager-splat's two splats per update, seed Alg. 2, up to rounding)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.lazySplat; }},
    {.key = "burnIn", .flag = "--burn-in", .label = "burn-in",
     .help = "per chain per iteration: updates that neither splat nor count",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = 1e9,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.burnIn; }},
    {.key = "epsilonS", .flag = "--eps-s", .label = "epsilon S",
     .help = "floor epsilon_S of the inverse kernel size",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = kUnbounded,
     .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.epsilonS; },
     .dragSpeed = 1e-5f, .logarithmic = true},
    {.key = "epsilonD", .flag = "--eps-d", .label = "epsilon D",
     .help = "floor epsilon_D of the inverse density",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 0, .max = kUnbounded,
     .minOpen = true,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.epsilonD; },
     .dragSpeed = 1e-5f, .logarithmic = true},
    {.key = "seedCandidates", .flag = "--seed-candidates", .label = "seed candidates",
     .help = "uniform candidates for seeding the chains (method.md §7.1)",
     .tier = EditTier::Estimator, .scope = SettingScope::Photon, .min = 1, .max = 1e9,
     .field = [](SessionSettings& s) -> SettingField { return &s.photon.seedCandidates; },
     .dragSpeed = 100.f},

    // The viewer alone: its snapshots and autosaves (the Snapshot panel edits them).
    {.key = "snapshotFolder", .flag = "--snapshot-dir", .label = "snapshot folder",
     .help = "folder for Ctrl+S snapshots and autosaves",
     .tier = EditTier::Display, .scope = SettingScope::Viewer,
     .field = [](SessionSettings& s) -> SettingField { return &s.snapshotFolder; },
     .settingsRow = false},
    {.key = "autosaveSeconds", .flag = "--autosave-seconds", .label = "autosave every seconds",
     .help = "autosave every S seconds of rendering (0 = off)",
     .tier = EditTier::Display, .scope = SettingScope::Viewer, .min = 0, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.autosaveSeconds; },
     .zeroMeans = "off", .settingsRow = false},
    {.key = "autosaveIterations", .flag = "--autosave-iterations",
     .label = "autosave every iterations", .help = "autosave every N iterations (0 = off)",
     .tier = EditTier::Display, .scope = SettingScope::Viewer, .min = 0, .max = kUnbounded,
     .field = [](SessionSettings& s) -> SettingField { return &s.autosaveIterations; },
     .zeroMeans = "off", .settingsRow = false},
};
// clang-format on

}  // namespace

std::span<const SettingSpec> settingTable() {
  return kSettings;
}

const SettingSpec* findSetting(std::string_view key) {
  for (const SettingSpec& s : kSettings)
    if (s.key == key) return &s;
  return nullptr;
}

std::string settingNumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string settingWordList(std::span<const std::string_view> words) {
  std::string list;
  for (std::string_view w : words) {
    if (!list.empty()) list += ", ";
    list += w;
  }
  return list;
}

std::string settingJsonText(const nlohmann::json& v) {
  if (v.is_array()) {
    std::string list;
    for (const nlohmann::json& entry : v) {
      if (!list.empty()) list += ',';
      list += settingJsonText(entry);
    }
    return list;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "on" : "off";
  if (v.is_number_unsigned()) return std::to_string(v.get<uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  return settingNumberText(v.get<double>());
}

std::string checkSettingNumber(const std::string& name, double v, double min, double max,
                               bool minOpen, bool maxOpen) {
  const bool aboveMin = minOpen ? v > min : v >= min;
  const bool belowMax = maxOpen ? v < max : v <= max;
  if (aboveMin && belowMax) return {};
  std::string range;
  if (max >= kUnbounded)
    range = std::string(minOpen ? "> " : ">= ") + settingNumberText(min);
  else
    range = std::string("in ") + (minOpen ? "(" : "[") + settingNumberText(min) + ", " +
            settingNumberText(max) + (maxOpen ? ")" : "]");
  return name + " must be " + range + ", not " + settingNumberText(v);
}

nlohmann::json settingsJson(const SessionSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingSpec& spec : kSettings)
    if (spec.scope == SettingScope::Every ||
        (spec.scope == SettingScope::Photon && !s.pathTracer()))
      j[spec.key] = settingValue(spec, s);
  j["environment"] = environmentJson(s.environment);
  return j;
}

nlohmann::json viewerSettingsJson(const SessionSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const SettingSpec& spec : kSettings)
    if (spec.scope == SettingScope::Viewer) j[spec.key] = settingValue(spec, s);
  return j;
}

}  // namespace quartet
