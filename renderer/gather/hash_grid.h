#pragma once
// Range search over one iteration's measurement points (method.md §2.2): a spatial hash grid in
// which every point is inserted into every cell its kernel overlaps (the disc of radius r_j and
// half-thickness h_j of camera/hit_key.h, tested as the cells meeting both its sphere and its
// slab), so a photon looks up one cell per level (below). Cells are hashed from their integer
// coordinates (Teschner et al. 2003, "Optimized Spatial Hashing for Collision Detection of
// Deformable Objects") into a table of about one bucket per insertion; a hash collision only
// adds candidates, which the caller tests exactly (camera/hit_key.h).
//
// Storage is flat (a counting sort: count per bucket, prefix sum, scatter), rebuilt every
// iteration in parallel with the buffers reused. Each bucket's entries are sorted by point
// index and deduplicated (two cells of one point may share a bucket), so the candidates of a
// position are the same whatever the thread count.
//
// Levels: SPPM radii are far from equal. Grazing footprints, radii that shrank only where
// photons landed and, above all, points seen through a curved mirror or glass (magnified
// footprints, 80x the mean on a glass sphere at 1024^2) span orders of magnitude. One cell size
// cannot serve them all: sized by the large spheres, a photon's cell holds thousands of small
// ones; sized by the small, a large sphere is inserted into millions of cells. So the grid is a
// stack of levels with cells c_k = c_0 * 2^k, c_0 twice the mean radius (the classic choice for
// equal radii), and a point lives in the lowest level whose cell is at least its diameter: it
// overlaps at most 8 of that level's cells, and a level's spheres all have r in (c_k/4, c_k/2],
// so the candidates of one cell are a bounded multiple of the spheres that contain the photon.
// A photon looks up one cell in each non-empty level whose bounds hold it. Each level has its
// own table, so the small levels of the few large spheres stay in cache.
#include <tbb/task_arena.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "camera/hit_key.h"
#include "camera/measurement_points.h"
#include "math/overwrite_allocator.h"
#include "math/vec.h"

namespace quartet {

struct HashGridStats {
  uint64_t points = 0;      // points inserted (valid, r_j > 0 and finite)
  uint64_t insertions = 0;  // (point, cell) pairs before bucket deduplication
  uint64_t tableSize = 0;   // buckets over all levels (each level's table a power of two)
  uint32_t levels = 0;      // non-empty levels
  uint32_t topLevel = 0;    // index k of the coarsest non-empty level (cell c_0 * 2^k)
  float cellSize = 0.f;     // c_0, the finest level's cell
};

class HashGrid {
 public:
  // From points.keys with their radii set (setKeyRadii); invalid points and radii ≤ 0 (or not
  // finite) are left out (a zero radius contains nothing: the hit test is |y − x_j| < r_j).
  void build(const MeasurementPoints& points, tbb::task_arena& arena);

  // Calls f(uint32_t pointIndex) once for each point stored in p's cell's bucket of every level,
  // level by level (finest first) and in increasing index within a level: a superset of the
  // points whose kernel (disc) contains p, in an order that does not depend on the thread count.
  template <class F>
  void forEachCandidate(vec3 p, F&& f) const {
    for (const Level& level : levels_) {
      if (!(p.x >= level.lo.x && p.y >= level.lo.y && p.z >= level.lo.z && p.x <= level.hi.x &&
            p.y <= level.hi.y && p.z <= level.hi.z))
        continue;  // outside every sphere of this level (and rejects NaN)
      const uint64_t b = bucketOf(level, cellCoord(level, p.x, 0), cellCoord(level, p.y, 1),
                                  cellCoord(level, p.z, 2));
      for (uint32_t e = bucketStart_[b], end = bucketStart_[b + 1]; e != end; ++e) {
        const uint32_t j = entries_[e];
        if (j == kDropped) break;  // a bucket's duplicates, moved to its end
        f(j);
      }
    }
  }

  const HashGridStats& stats() const { return stats_; }

  // Levels k = 0 .. kMaxLevels − 1; c_0 ≥ extent / 2^30 (hash_grid.cpp), so the top level's
  // cell spans the whole extent and any radius finds a level.
  static constexpr int kMaxLevels = 32;

  // Relative enlargement of every sphere and slab when choosing its cells, so float rounding in
  // the exact test (|y − x|² < r² and |(y − x)·n| < h, camera/hit_key.h) never admits a photon
  // outside the cells of x.
  static constexpr double kRadiusMargin = 1e-5;

 private:
  struct Level {
    vec3 lo{kInfinity}, hi{-kInfinity};  // float bounds of the level's enlarged spheres
    double cell = 1.0, invCell = 1.0;
    uint64_t tableBegin = 0;  // first bucket of the level's table
    int shift = 63;           // 64 − log2(level's table size)
    uint32_t index = 0;       // k
  };
  int64_t cellCoord(const Level& level, double x, int axis) const {
    return static_cast<int64_t>(std::floor((x - origin_[axis]) * level.invCell));
  }
  // Teschner et al.'s XOR of coordinates times large primes, then a Fibonacci (multiplicative)
  // hash so the power-of-two table takes the well-mixed high bits.
  static uint64_t bucketOf(const Level& level, int64_t x, int64_t y, int64_t z) {
    const uint64_t h = (static_cast<uint64_t>(x) * 73856093ull) ^
                       (static_cast<uint64_t>(y) * 19349663ull) ^
                       (static_cast<uint64_t>(z) * 83492791ull);
    return level.tableBegin + ((h * 0x9e3779b97f4a7c15ull) >> level.shift);
  }
  // The build's passes, in order (hash_grid.cpp).
  struct PointSummary;
  struct LevelSummary;
  PointSummary summarize(std::span<const HitKey> keys) const;
  std::array<Level, kMaxLevels> chooseCells(const PointSummary& summary);
  LevelSummary assignLevels(std::span<const HitKey> keys, const std::array<Level, kMaxLevels>& all);
  void layOutLevels(const LevelSummary& perLevel, const std::array<Level, kMaxLevels>& all);
  void fillBuckets(std::span<const HitKey> keys);

  template <class OnCell>
  void forEachOverlappedCell(const Level& level, const HitKey& key, OnCell&& onCell) const;
  uint64_t countOverlappedCells(const Level& level, const HitKey& key) const;

  HashGridStats stats_;
  dvec3 origin_{0.0};          // lower corner of every level's cell 0
  std::vector<Level> levels_;  // the non-empty ones, finest first
  // Bucket b's entries are [bucketStart_[b], bucketStart_[b + 1]): 4 B per bucket (against the
  // ≤ 300 B per pixel memory budget), the two reads one cache line apart at most.
  // Sized without initialisation (math/overwrite_allocator.h), then written by the build's
  // parallel passes, which first-touch a grown table on every worker.
  OverwriteVector<uint32_t> bucketStart_;
  OverwriteVector<uint32_t> entries_;
  static constexpr uint32_t kDropped = ~0u;  // fills a bucket's tail after deduplication
  // Build scratch, kept for reuse across iterations.
  OverwriteVector<uint8_t> pointLevel_;  // level k of each inserted point
};

}  // namespace quartet
