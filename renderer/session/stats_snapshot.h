#pragma once
// An immutable picture of the session after one iteration (architecture.md "Threads"): what the
// panels show and the snapshot sidecar records. Copied, never shared mutably.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "integrator/path_tracer.h"
#include "integrator/photon_stats.h"
#include "io/image.h"
#include "session/session_settings.h"

namespace quartet {

// Values over iterations since the last reset, thinned by two whenever kHistoryCapacity is
// reached so a render of any length keeps a bounded, evenly spread history.
inline constexpr size_t kHistoryCapacity = 2048;

struct ErrorSample {
  double seconds = 0.0;
  uint64_t iteration = 0;
  double relMse = 0.0, rmse = 0.0;
};

struct StatsHistory {
  std::vector<float> seconds;                                 // elapsed render time
  std::array<std::vector<float>, kChainCount> normalization;  // b_c
  std::array<std::vector<float>, kChainCount> acceptance;     // this iteration's rate
  std::array<std::vector<float>, kChainCount - 1> swapRate;   // this iteration's rate
  std::vector<ErrorSample> error;                             // against the loaded reference
  uint64_t stride = 1;                                        // iterations per entry

  void clear() { *this = StatsHistory{}; }
};

struct StatsSnapshot {
  SessionSettings settings;
  std::string sceneName, cameraName, effects;
  std::string environment;  // EnvironmentSettings::describe(), empty when there is none
  Camera view;  // the camera this frame was rendered from (after any orbit, pan or dolly)
  uint64_t integratorGeneration = 0;                    // builds of the integrator (every reset)
  uint64_t sceneGeneration = 0;                         // scene loads
  std::array<uint64_t, kEditTierCount> appliedEdits{};  // per tier, since the session began
  uint64_t iterations = 0;           // since the last reset (pt: samples per pixel)
  double elapsedSeconds = 0.0;       // render time since the last reset
  double iterationSeconds = 0.0;     // the last iteration
  double lightPathsPerSecond = 0.0;  // pt: camera samples per second
  bool paused = false, budgetReached = false;
  // A frame published while an iteration runs (PhotonIntegrator's IterationProgress): the image
  // is the running estimate of iteration `iterations` + 1, `inFlight` of its light pass traced;
  // directOnly: the first iteration's camera pass alone. The stats are those of the last
  // iteration that landed.
  bool running = false, directOnly = false, probing = false, seeding = false;
  double inFlight = 0.0;
  double firstImageSeconds = 0.0;  // from the start of loading the scene to its first frame
  PhotonStats photon;              // photon methods
  PathTracerStats pathTracer;      // pt
  StatsHistory history;
  std::string referencePath;  // "" when none is loaded
};

// One published frame: the image, per-pixel readouts and the stats, all of the same iteration.
struct SessionFrame {
  Image image;
  // Chain chainView's contribution (PhotonIntegrator::chainRadiance), published only while the
  // display asks for it; empty when chainView is kEstimateView.
  Image chainImage;
  int chainView = kEstimateView;
  std::vector<float> radius;               // SPPM radius per pixel (empty for pt)
  std::vector<float> sampleCount;          // SPPM accumulated photon count N per pixel, pt: spp
  std::shared_ptr<const Image> reference;  // the loaded reference, if its size matches
  StatsSnapshot stats;
  uint64_t sequence = 0;  // increases with every publication

  // What the display shows for the requested view: the estimate at once when it is asked for,
  // else the chain image this frame carries (until a frame of the newly asked chain arrives).
  const Image& shownImage(int requestedView) const {
    return requestedView != kEstimateView && chainView != kEstimateView ? chainImage : image;
  }
};

// The "stats" object of a snapshot sidecar (as quartet-render writes it, plus the session's).
nlohmann::json statsJson(const StatsSnapshot& s);
nlohmann::json displayJson(const DisplaySettings& d);

}  // namespace quartet
