#pragma once
// Range search over one iteration's measurement points (method.md §2.2): a spatial hash grid in
// which every point is inserted into every cell its sphere of radius r_j overlaps, so a photon
// looks up exactly one cell. Cells are hashed from their integer coordinates (Teschner et al.
// 2003, "Optimized Spatial Hashing for Collision Detection of Deformable Objects") into a table
// of ~2× the number of insertions; a hash collision only adds candidates, which the caller
// tests exactly (photon_gather.h).
//
// Storage is flat (a counting sort: count per bucket, prefix sum, scatter), rebuilt every
// iteration in parallel with the buffers reused. Each bucket's entries are sorted by point
// index and deduplicated (two cells of one point may share a bucket), so the candidates of a
// position are the same whatever the thread count.
//
// Cell size: twice the mean radius, the usual choice for equal radii (a sphere then overlaps
// at most 8 cells). SPPM radii are far from equal — grazing footprints, radii that shrank only
// where photons landed — and the classic cell sized by the largest radius would put most points
// of a big image into a handful of cells, while a small cell would insert a huge sphere into
// millions. So the few (≤ kMaxLargePoints) largest spheres may stay out of the cells on a short
// list that every query also returns; the cell grows only as far as needed for every other
// sphere to have r ≤ kLargeRadius cells (≤ 6³ cells each).
#include <tbb/task_arena.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "camera/measurement_points.h"
#include "gather/hit_key.h"
#include "math/vec.h"

namespace quartet {

struct HashGridStats {
  uint64_t points = 0;       // points inserted (valid, r_j > 0 and finite)
  uint64_t insertions = 0;   // (point, cell) pairs before bucket deduplication
  uint64_t tableSize = 0;    // buckets, a power of two
  uint64_t largePoints = 0;  // points kept out of the cells, tested by every query
  float cellSize = 0.f;
};

class HashGrid {
 public:
  // radius[j] is r_j for points.points[j]; invalid points and radii ≤ 0 (or not finite) are
  // left out (a zero radius contains nothing: the hit test is |y − x_j| < r_j).
  void build(const MeasurementPoints& points, std::span<const float> radius,
             tbb::task_arena& arena);

  // Calls f(uint32_t pointIndex) once for each point stored in p's cell's bucket and each large
  // point, in increasing index: a superset of the points whose sphere contains p.
  template <class F>
  void forEachCandidate(vec3 p, F&& f) const {
    if (stats_.points == 0) return;
    if (!(p.x >= lo_.x && p.y >= lo_.y && p.z >= lo_.z && p.x <= hi_.x && p.y <= hi_.y &&
          p.z <= hi_.z))
      return;  // outside every sphere (and rejects NaN)
    const uint64_t b = bucketOf(cellCoord(p.x, 0), cellCoord(p.y, 1), cellCoord(p.z, 2));
    const BucketRange range = buckets_[b];
    const uint32_t* e = entries_.data() + range.begin;
    const uint32_t* end = entries_.data() + range.end;
    const uint32_t* l = large_.data();
    const uint32_t* lEnd = l + large_.size();
    // Merge of two sorted lists without common elements (a large point is never in a bucket).
    while (e != end && l != lEnd) f(*e < *l ? *e++ : *l++);
    while (e != end) f(*e++);
    while (l != lEnd) f(*l++);
  }

  const HashGridStats& stats() const { return stats_; }
  // The hit-test data of every point (indexed like the points, invalid ones included).
  std::span<const HitKey> keys() const { return keys_; }

  // At most this many points are kept out of the cells as "large" (see build).
  static constexpr int kMaxLargePoints = 32;
  // A point is large when its radius exceeds this many cells.
  static constexpr double kLargeRadius = 2.0;

  // Relative enlargement of every sphere when choosing its cells, so float rounding in the exact
  // test |y − x|² < r² (photon_gather.h) never admits a photon outside the cells of x.
  static constexpr double kRadiusMargin = 1e-5;

 private:
  int64_t cellCoord(double x, int axis) const {
    return static_cast<int64_t>(std::floor((x - origin_[axis]) * invCell_));
  }
  // Teschner et al.'s XOR of coordinates times large primes, then a Fibonacci (multiplicative)
  // hash so the power-of-two table takes the well-mixed high bits.
  uint64_t bucketOf(int64_t x, int64_t y, int64_t z) const {
    const uint64_t h = (static_cast<uint64_t>(x) * 73856093ull) ^
                       (static_cast<uint64_t>(y) * 19349663ull) ^
                       (static_cast<uint64_t>(z) * 83492791ull);
    return (h * 0x9e3779b97f4a7c15ull) >> shift_;
  }
  template <class OnCell>
  void forEachOverlappedCell(vec3 p, float r, OnCell&& onCell) const;
  uint64_t countOverlappedCells(vec3 p, float r) const;

  HashGridStats stats_;
  dvec3 origin_{0.0};
  double invCell_ = 1.0, cell_ = 1.0;
  vec3 lo_{kInfinity}, hi_{-kInfinity};  // bounds of the enlarged spheres
  int shift_ = 63;                       // 64 − log2(tableSize)
  // Begin and end side by side: a query's bucket costs one cache miss, not two.
  struct BucketRange {
    uint32_t begin, end;
  };
  std::vector<BucketRange> buckets_;
  std::vector<uint32_t> entries_;
  std::vector<uint32_t> large_;  // points with r_j > kLargeRadius × cell, increasing index
  std::vector<HitKey> keys_;     // indexed like the points
  // Build scratch, kept for reuse across iterations.
  std::vector<uint32_t> pointFirst_;   // exclusive prefix sum of each point's cell count
  std::vector<uint32_t> entryBucket_;  // bucket of each (point, cell) insertion
  std::vector<uint32_t> bucketCount_;  // insertions per bucket
};

}  // namespace quartet
