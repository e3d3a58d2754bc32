#pragma once
// The light passes' streams of paths (the integrator's replica units, the probe's streams), each
// its own task in the caller's arena: a thread that finishes early takes the next, so a thread
// the host slows runs fewer streams instead of holding the others at the pass's next merge.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include "scene/embree_bvh.h"  // enableFlushToZero

namespace quartet {

// Streams of stateless (uniform) paths per pass: 32, or 8 per thread where that is more. Up to 4
// threads the count, hence every stream's paths, does not depend on the thread count; 8 per
// thread keep a pass's end waiting half a stream, a small share of a thread's.
inline int uniformStreamCount(int threads) {
  return threads > 4 ? 8 * threads : 32;
}

// Calls f(s) for every stream s < streams, one task each, with flush-to-zero on.
template <class F>
void forEachStream(tbb::task_arena& arena, int streams, F&& f) {
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, streams, 1),
        [&](const tbb::blocked_range<int>& r) {
          enableFlushToZero();
          for (int s = r.begin(); s != r.end(); ++s) f(s);
        },
        tbb::simple_partitioner());
  });
}

}  // namespace quartet
