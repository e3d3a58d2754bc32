#pragma once
// Where a light path's time goes (a cost table per component, for the bench's performance section),
// measured by sampling rather than by timers: the light pass marks which component each thread is
// in with one thread-local byte store at every change (markCost), and a CPU-time profiling signal
// (SIGPROF, ITIMER_PROF) counts samples against the interrupted thread's mark. A timer pair per
// candidate test or per mutation would cost more than the work it measures; a byte store
// costs a cycle, so the marks stay in every build and only the bench turns the sampler on.
//
// The phases around the light pass run on every worker at once from one coordinating thread
// (the camera pass, the grid, the film update); they are marked by one process-wide phase
// (markPhase) instead, which the sampler prefers to the thread marks outside the light pass.
#include <array>
#include <cstdint>

namespace quartet {

enum class CostComponent : uint8_t {
  // Phases (markPhase): whole steps of an iteration.
  CameraPass,
  GridBuild,
  Importances,  // per-point importances, D_uni clusters
  RadiusProbe,  // the first iteration's choice of the initial radius
  Seeding,      // seeding and re-evaluating the chains
  FilmUpdate,   // normalisation, SPPM update, D_uni sums
  LightPass,    // the thread marks below say where
  // Within the light pass (markCost), per light sub-path:
  PrimarySamples,  // reading u: fresh draws (L0) or mutations (L1–L3)
  Emission,        // choosing a light and sampling its emission
  Trace,           // Embree's closest-hit query
  SurfaceHit,      // interpolating the hit (normals, uvs, colours)
  Bsdf,            // resolving and sampling the BSDF, Russian roulette
  Gather,          // hash-grid candidates, the hit test, each deposit's contribution
  Targets,         // T_c of the path, photon counts
  ChainStep,       // Metropolis–Hastings bookkeeping, accept/reject
  Exchange,        // replica exchanges and normalisation sums
  MisSplat,        // chain MIS weights and the splat into the deposit log
  Merge,           // merging the deposit logs into the shared sums
  Other,
  kCount
};
inline constexpr int kCostComponents = static_cast<int>(CostComponent::kCount);

const char* costComponentName(CostComponent c);

namespace cost_detail {
// initial-exec: the renderer is linked statically, so the mark is one store at %fs:offset
// instead of a __tls_get_addr call under -fPIC; constinit: no TLS wrapper call either;
// volatile: the store before fully inlined code is not merged into the next one. The signal
// handler reads it on the interrupted thread: the C++ standard does not call that signal-safe,
// but an initial-exec thread-local is plain memory at a fixed offset from the thread pointer.
inline constinit thread_local volatile CostComponent tMark
    __attribute__((tls_model("initial-exec"))) = CostComponent::Other;
}  // namespace cost_detail

inline void markCost(CostComponent c) {
  cost_detail::tMark = c;
}
void markPhase(CostComponent phase);

// The sampler: at most one at a time per process. start() clears the counts and arms a 1 ms
// CPU-time timer (all threads' CPU time; the kernel's tick, HZ, bounds its real rate: 4 ms at
// HZ = 250), so samples give shares of CPU time, which a caller scales by the CPU seconds it
// measured itself; stop() disarms it. Samples are counted into the slot
// of the current `side` (setCostSide), so interleaved runs of several methods in one process
// keep apart.
inline constexpr int kCostSides = 32;
using CostSamples = std::array<uint64_t, kCostComponents>;
bool startCostSampler();  // false if the timer or handler could not be installed
void stopCostSampler();
void setCostSide(int side);  // 0 .. kCostSides − 1; other values count nowhere
CostSamples costSamples(int side);

}  // namespace quartet
