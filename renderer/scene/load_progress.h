#pragma once
// Watching a scene load (the viewer's progress bar, quartet-render's phase lines) and stopping
// it: the loader and the BVH build report their phase and the fraction of the whole load done,
// on the loading thread, and stop with LoadCancelled once told to.
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

namespace quartet {

struct LoadProgress {
  // Called at each phase's start and as long phases advance; `fraction` of the whole load in
  // [0, 1], rising.
  std::function<void(const char* phase, double fraction)> report;
  const std::atomic<bool>* cancel = nullptr;  // polled between pieces of work

  bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
  // Reports, then throws LoadCancelled when cancelled.
  void at(const char* phase, double fraction) const;
};

class LoadCancelled : public std::runtime_error {
 public:
  LoadCancelled() : std::runtime_error("loading cancelled") {}
};

// Where each phase starts in the fraction of the whole load: reading and parsing dominate small
// scenes, the geometry and BVH large ones.
inline constexpr double kLoadParseStart = 0.05, kLoadMaterialsStart = 0.3, kLoadGeometryStart = 0.4,
                        kLoadLightsStart = 0.65, kLoadBvhStart = 0.7;

}  // namespace quartet
