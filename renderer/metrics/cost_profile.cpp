#include "metrics/cost_profile.h"

#include <signal.h>
#include <sys/time.h>

#include <atomic>

namespace quartet {

namespace {

std::atomic<int> gPhase{static_cast<int>(CostComponent::Other)};
std::atomic<int> gSide{-1};
// Lock-free counters: the signal handler may only touch these (async-signal-safe).
std::array<std::array<std::atomic<uint64_t>, kCostComponents>, kCostSides> gSamples{};
static_assert(std::atomic<uint64_t>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the handler may only use lock-free atomics");
struct sigaction gPrevious {};
itimerval gPreviousTimer{};
bool gRunning = false;

void onProfilingTick(int) {
  const int side = gSide.load(std::memory_order_relaxed);
  if (side < 0 || side >= kCostSides) return;
  int c = gPhase.load(std::memory_order_relaxed);
  if (c == static_cast<int>(CostComponent::LightPass)) c = static_cast<int>(cost_detail::tMark);
  if (c < 0 || c >= kCostComponents) c = static_cast<int>(CostComponent::Other);
  gSamples[side][c].fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

const char* costComponentName(CostComponent c) {
  switch (c) {
    case CostComponent::CameraPass:
      return "camera pass";
    case CostComponent::GridBuild:
      return "grid build";
    case CostComponent::Importances:
      return "importances";
    case CostComponent::RadiusProbe:
      return "radius probe";
    case CostComponent::Seeding:
      return "seeding";
    case CostComponent::FilmUpdate:
      return "film update";
    case CostComponent::LightPass:
      return "light pass (unmarked)";
    case CostComponent::PrimarySamples:
      return "primary samples";
    case CostComponent::Emission:
      return "emission";
    case CostComponent::Trace:
      return "trace";
    case CostComponent::SurfaceHit:
      return "surface hit";
    case CostComponent::Bsdf:
      return "bsdf";
    case CostComponent::Gather:
      return "gather";
    case CostComponent::Targets:
      return "targets";
    case CostComponent::ChainStep:
      return "chain step";
    case CostComponent::Exchange:
      return "exchange";
    case CostComponent::MisSplat:
      return "mis + splat";
    case CostComponent::Merge:
      return "merge";
    case CostComponent::Other:
    case CostComponent::kCount:
      break;
  }
  return "other";
}

void markPhase(CostComponent phase) {
  gPhase.store(static_cast<int>(phase), std::memory_order_relaxed);
}

bool startCostSampler() {
  if (gRunning) return false;
  for (auto& side : gSamples)
    for (auto& n : side) n.store(0, std::memory_order_relaxed);
  struct sigaction action {};
  action.sa_handler = onProfilingTick;
  action.sa_flags = SA_RESTART;  // TBB's waits and any I/O resume after a tick
  sigemptyset(&action.sa_mask);
  if (sigaction(SIGPROF, &action, &gPrevious) != 0) return false;
  itimerval timer{};
  timer.it_interval.tv_usec = 1000;
  timer.it_value.tv_usec = 1000;
  if (setitimer(ITIMER_PROF, &timer, &gPreviousTimer) != 0) {
    sigaction(SIGPROF, &gPrevious, nullptr);
    return false;
  }
  gRunning = true;
  return true;
}

void stopCostSampler() {
  if (!gRunning) return;
  gSide.store(-1, std::memory_order_relaxed);
  itimerval off{};
  setitimer(ITIMER_PROF, &off, nullptr);
  // A tick raised just before the timer stopped may still be pending on some thread; SIGPROF's
  // default action ends the process. Ignoring the signal discards it, then the previous handler
  // and timer come back.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPROF, &ignore, nullptr);
  sigaction(SIGPROF, &gPrevious, nullptr);
  setitimer(ITIMER_PROF, &gPreviousTimer, nullptr);
  gRunning = false;
}

void setCostSide(int side) {
  gSide.store(side, std::memory_order_relaxed);
}

CostSamples costSamples(int side) {
  CostSamples out{};
  if (side < 0 || side >= kCostSides) return out;
  for (int c = 0; c < kCostComponents; ++c)
    out[c] = gSamples[side][c].load(std::memory_order_relaxed);
  return out;
}

}  // namespace quartet
