#pragma once
// Scheduling priority of the calling thread (Linux: its nice value; elsewhere a no-op).

namespace quartet {

// Adds `increment` to the calling thread's nice value. Threads it creates afterwards inherit
// the value — TBB's workers included, which the render thread starts (its first parallel
// loop or Embree build) — so one call covers the whole render pool. Returns false (and changes
// nothing) where per-thread priorities are unavailable.
bool lowerThreadPriority(int increment);

// The calling thread's nice value (0 where unavailable).
int threadNiceValue();

}  // namespace quartet
