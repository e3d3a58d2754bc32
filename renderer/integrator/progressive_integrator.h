#pragma once
// The one progressive renderer that every loop drives (the viewer's session, quartet-render,
// quartet-reference, the benchmarks), whatever the method: a step is a path-tracer pass (one
// sample per pixel) or a photon iteration (method.md §2). The path tracer and the photon
// integrator implement it; makeIntegrator builds either from a method name (render_methods.h).
// One virtual call per step or per image, none per path.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace quartet {

struct Scene;
class EmbreeBvh;
struct Camera;
struct PhotonSettings;
struct PathTracerStats;
struct PhotonStats;

// What a viewer sees of an iteration before it lands: a first image within a second, a refresh at
// least twice a second whatever an iteration costs.
struct IterationProgress {
  // Of the light pass traced (probing: of the radius probe; directOnly: of the camera pass).
  double fraction = 0.0;
  bool probing = false;  // the first iteration's radius probe (initial_radius.h) is running
  bool seeding = false;  // the chains' seeding (method.md §7.1): its uniform candidates shown
  // Interleaved RGB: the image as if the iteration ended now, its photons so far extrapolated
  // to the whole pass (directOnly: the first iteration's camera pass alone, direct light).
  std::vector<float> radiance;
  bool directOnly = false;
};

struct IterationControl {
  // Polled between light-pass rounds: once true, the step returns false within a few rounds,
  // leaving the integrator unusable (a viewer stopping or resetting drops it).
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread after the first iteration's camera pass and then after each
  // piece of the probe, the seeding and the light pass, pieces sized to last progressPeriod
  // seconds (the probe's and seeding's half of it) at the last piece's rate, while the workers
  // wait.
  std::function<void(const IterationProgress&)> onProgress;
  double progressPeriod = 0.3;
};

// What every method reports, and beside it the method's own statistics: exactly one of
// pathTracer and photon is set, pointing into the integrator, valid until its next step.
struct ProgressiveStats {
  uint64_t iterations = 0;        // steps completed: samples per pixel (pt), photon iterations
  uint64_t paths = 0;             // camera paths (pt) or light sub-paths (photon methods) traced
  uint64_t droppedNonFinite = 0;  // NaN/inf or negative contributions kept off the film
  const PathTracerStats* pathTracer = nullptr;
  const PhotonStats* photon = nullptr;
};

class ProgressiveIntegrator {
 public:
  virtual ~ProgressiveIntegrator() = default;

  // One step; false when control->cancel stopped it: the image stays that of the steps completed
  // before, and no further step may run. A path-tracer pass is never cut and shows no progress;
  // without a control a photon iteration's light pass runs in one piece.
  virtual bool step(const IterationControl* control = nullptr) = 0;
  virtual ProgressiveStats progressiveStats() const = 0;
  virtual nlohmann::json statsJson() const = 0;  // the "stats" of PREFIX.json
  // The estimate so far, interleaved linear RGB, row-major from the top-left pixel.
  virtual std::vector<float> radiance() const = 0;
  // Per pixel, for the viewer's hover readout: the photon count N of a photon method, the
  // samples of the path tracer.
  virtual std::vector<float> sampleCounts() const = 0;
  // Per pixel, the SPPM gather radius; empty for the path tracer.
  virtual std::vector<float> radii() const { return {}; }
  // A photon method's photon term alone (with next-event direct light: the indirect light);
  // empty for the path tracer.
  virtual std::vector<float> photonRadiance() const { return {}; }

  // The per-chain view (PhotonIntegrator::chainRadiance): whether the method runs chain c, and
  // whether the next steps keep each chain's image. The path tracer has no chains.
  virtual bool hasChain(int /*c*/) const { return false; }
  virtual void setChainImages(bool /*keep*/) {}
  virtual std::vector<float> chainRadiance(int /*c*/) const { return {}; }

  // Proposal-tier edits (architecture.md) from the next step on, without a reset; "" when
  // applied, else a one-line problem (the edit then needs a new integrator). The path tracer
  // has no proposal settings: nothing to apply.
  virtual std::string applyProposalSettings(const PhotonSettings& /*s*/) { return {}; }
  // After the last step: frees what only a step in flight needs, so that making and writing the
  // images does not add to the peak; a later step allocates it again.
  virtual void releaseWorkingMemory() {}
};

// The integrator of `method` ("pt" or a photon method, render_methods.h). The path tracer takes
// the image size, depth, seed and threads from `settings`. Throws std::runtime_error (one line)
// when the method is unknown or its settings cannot run.
std::unique_ptr<ProgressiveIntegrator> makeIntegrator(const Scene& scene, const EmbreeBvh& bvh,
                                                      const Camera& camera, std::string_view method,
                                                      const PhotonSettings& settings);

}  // namespace quartet
