#pragma once
// What a RenderSession renders and how the viewer shows it, and the edit tiers of
// architecture.md: each setting belongs to the tier that decides what a change costs.
#include <cstdint>
#include <string>
#include <string_view>

#include "integrator/photon_integrator.h"
#include "io/tonemap.h"
#include "scene/environment.h"

namespace quartet {

// display: GUI and shaders only; proposal: next iteration; estimator: reset film and chains;
// scene: rebuild (camera, scene, resolution).
enum class EditTier : uint8_t { Display, Proposal, Estimator, Scene };
inline constexpr int kEditTierCount = 4;

constexpr std::string_view editTierName(EditTier tier) {
  switch (tier) {
    case EditTier::Display:
      return "display";
    case EditTier::Proposal:
      return "proposal";
    case EditTier::Estimator:
      return "estimator";
    case EditTier::Scene:
      return "scene";
  }
  return "display";
}

// What the display shader shows (shaders/display.frag's `mode`).
enum class DisplayMode : int { Color = 0, FalseColor = 1, Difference = 2, RelativeError = 3 };

struct DisplaySettings {
  float exposureStops = 0.f;
  ToneCurve curve = ToneCurve::Clamp;
  DisplayMode mode = DisplayMode::Color;
  // False colour maps log2 luminance from minStops (blue) to maxStops (red).
  float falseColorMinStops = -8.f, falseColorMaxStops = 4.f;
  // Which image is shown: kEstimateView (the full estimate) or chain c's contribution to the
  // photon term (photon methods whose method enables chain c; the path tracer has no chains).
  int chainView = -1;
};

inline constexpr int kEstimateView = -1;

struct SessionSettings {
  std::string scenePath;
  std::string cameraSpec;  // as quartet-render --camera
  // Scene tier: a change re-lights the loaded scene (setEnvironment), without reading its file.
  EnvironmentSettings environment;
  std::string method = "fourchain";  // "pt" or a photon method (photon_methods.h)
  PhotonSettings photon;             // width, height, seed, threads and maxDepth serve "pt" too
  // Budget (0 = none): the session pauses when it is reached. Display tier: it does not touch
  // the estimate.
  uint64_t budgetIterations = 0;
  double budgetSeconds = 0.0;
  // Snapshots and autosave (0 = off). Display tier.
  std::string snapshotFolder = "snapshots";
  double autosaveSeconds = 0.0;
  uint64_t autosaveIterations = 0;

  bool pathTracer() const { return method == "pt"; }
};

// Empty when the settings can run, else one line saying what is wrong.
std::string validateSessionSettings(const SessionSettings& s);

}  // namespace quartet
