#pragma once
// The per-pixel loops of an iteration (importances, radii, film update), split over the
// iteration's arena: each touches a few bytes per pixel, so blocks of 4096 pixels keep the
// scheduling cost far below the work, and in the first iteration the pages they write are
// first touched on every worker, not page-faulted in by one thread (the photon methods are to
// scale ≥ 1.9× from one thread to two).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>

namespace quartet {

// Calls f(j) for every pixel j < pixels.
template <class F>
void forEachPixel(tbb::task_arena& arena, size_t pixels, F&& f) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, pixels, 4096),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t j = r.begin(); j != r.end(); ++j) f(j);
                      });
  });
}

// Calls f(begin, end) for ranges that cover the pixels once.
template <class F>
void forEachPixelRange(tbb::task_arena& arena, size_t pixels, F&& f) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, pixels, 4096),
                      [&](const tbb::blocked_range<size_t>& r) { f(r.begin(), r.end()); });
  });
}

}  // namespace quartet
