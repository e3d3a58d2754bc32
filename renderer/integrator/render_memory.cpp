#include "integrator/render_memory.h"

#include "io/process_memory.h"

#include <tbb/info.h>
#include <algorithm>
#include <cstdio>
#include <string>

namespace quartet {
namespace {

// Peak RSS (ru_maxrss) of quartet-render on the Cornell box, fourchain, 1024², 2048² and
// 3840×2160, threads 1 and 2 (Debian 12, g++ 12, Release; 2026-12-17, with
// measurement points as three records, the grid's cells covering the disc, the clusters' tree
// sized exactly): 302–305, 288–289 and 267 B per pixel whatever the thread count, 283 B/px of
// growth from 1024² to 2048² (sppm and rapt less: 246–266); each thread adds its share of the
// deposit logs (~6 MB, bounded by the light pass's chunks, not the image) and its chains' records.
// The path tracer at ~72 B per pixel (double film, float image, PNG). Rounded up, so the estimate
// stays above the measurement.
constexpr double kPhotonBytesPerPixel = 330.0;
constexpr double kPhotonBytesPerWorker = 16.0 * 1024 * 1024;
constexpr double kPathTracerBytesPerPixel = 96.0;
// A RenderSession keeps up to three frames alive (published, held by the GUI, being built),
// each with the image, a chain image, radius and sample count: 3 x 32 B per pixel.
constexpr double kSessionBytesPerPixel = 96.0;
// Scene, BVH, Embree and TBB, independent of the image size (the Cornell box needs ~12 MB).
constexpr double kFixedBytes = 64.0 * 1024 * 1024;

}  // namespace

double estimatePeakBytes(const RenderFootprint& f) {
  const double pixels = static_cast<double>(f.width) * static_cast<double>(f.height);
  const int workers = f.threads > 0 ? f.threads : std::max(1, tbb::info::default_concurrency());
  double perPixel = f.pathTracer ? kPathTracerBytesPerPixel : kPhotonBytesPerPixel;
  if (f.session) perPixel += kSessionBytesPerPixel;
  const double perWorker = f.pathTracer ? 0.0 : kPhotonBytesPerWorker * workers;
  return kFixedBytes + perWorker + perPixel * pixels;
}

std::string checkRenderMemory(const RenderFootprint& f, const std::string& method) {
  const double needed = estimatePeakBytes(f);
  const double usable = usableMemoryBytes();
  if (needed <= usable) return {};
  const int workers = f.threads > 0 ? f.threads : std::max(1, tbb::info::default_concurrency());
  std::string what =
      "image " + std::to_string(f.width) + "x" + std::to_string(f.height) + " (" + method;
  if (!f.pathTracer)
    what += ", " + std::to_string(workers) + (workers == 1 ? " thread" : " threads");
  return what + ") needs about " + gigabytes(needed) + " of memory, more than the " +
         gigabytes(usable) + " this process can use; lower the image size" +
         (f.pathTracer || workers == 1 ? "" : " or the thread count");
}

}  // namespace quartet
