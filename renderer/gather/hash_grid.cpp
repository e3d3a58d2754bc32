#include "gather/hash_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_scan.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <stdexcept>

namespace quartet {
namespace {

// At most 2^30 cells along an axis: keeps floor((x − origin)/cell) exact enough in double that
// the cell boundaries seen by a photon and by the insertion differ by < kCellSlack cells.
constexpr double kMaxCellsPerAxis = 1073741824.0;
constexpr double kCellSlack = 1e-6;
constexpr size_t kGrain = 1024;

bool inserted(const MeasurementPoint& m, float r) {
  return m.valid && r > 0.f && std::isfinite(r);
}

// The kMaxLargePoints + 1 largest radii seen, in decreasing order (0-padded). The values (not
// which points hold them) are unique, so any reduction order gives the same array.
struct LargestRadii {
  static constexpr int kCount = HashGrid::kMaxLargePoints + 1;
  std::array<float, kCount> r{};
  void add(float x) {
    if (!(x > r[kCount - 1])) return;
    int i = kCount - 1;
    for (; i > 0 && r[i - 1] < x; --i) r[i] = r[i - 1];
    r[i] = x;
  }
};

struct PointSummary {
  uint64_t count = 0;
  double radiusSum = 0.0;
  dvec3 lo{std::numeric_limits<double>::infinity()};
  dvec3 hi{-std::numeric_limits<double>::infinity()};
  LargestRadii largest;
  void join(const PointSummary& o) {
    for (float x : o.largest.r) largest.add(x);
    count += o.count;
    radiusSum += o.radiusSum;
    lo = glm::min(lo, o.lo);
    hi = glm::max(hi, o.hi);
  }
};

// Exclusive prefix sum of v[0..n): calls write(i, Σ_{i' < i} v[i']) for every i, returns the
// total. Integer sums: the same result for any split, hence any thread count.
template <class Write>
uint64_t exclusiveScan(const std::vector<uint32_t>& v, size_t n, Write&& write) {
  return tbb::parallel_scan(
      tbb::blocked_range<size_t>(0, n, 4 * kGrain), uint64_t{0},
      [&](const tbb::blocked_range<size_t>& r, uint64_t sum, bool final) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const uint64_t c = v[i];
          if (final) write(i, static_cast<uint32_t>(sum));
          sum += c;
        }
        return sum;
      },
      [](uint64_t a, uint64_t b) { return a + b; });
}

}  // namespace

template <class OnCell>
void HashGrid::forEachOverlappedCell(vec3 p, float r, OnCell&& onCell) const {
  const double rr = static_cast<double>(r) * (1.0 + kRadiusMargin);
  const dvec3 pd(p);
  int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cellCoord(pd[a] - rr, a);
    hi[a] = cellCoord(pd[a] + rr, a);
  }
  // Squared distance from p to the cell along one axis, the cell grown by kCellSlack.
  auto axisDistance2 = [&](int a, int64_t i) {
    const double cellLo = origin_[a] + (static_cast<double>(i) - kCellSlack) * cell_;
    const double cellHi = origin_[a] + (static_cast<double>(i) + 1.0 + kCellSlack) * cell_;
    const double d = std::max({0.0, cellLo - pd[a], pd[a] - cellHi});
    return d * d;
  };
  const double r2 = rr * rr;
  for (int64_t z = lo[2]; z <= hi[2]; ++z) {
    const double dz = axisDistance2(2, z);
    if (dz > r2) continue;
    for (int64_t y = lo[1]; y <= hi[1]; ++y) {
      const double dyz = dz + axisDistance2(1, y);
      if (dyz > r2) continue;
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
        if (dyz + axisDistance2(0, x) <= r2) onCell(x, y, z);
    }
  }
}

uint64_t HashGrid::countOverlappedCells(vec3 p, float r) const {
  uint64_t n = 0;
  forEachOverlappedCell(p, r, [&](int64_t, int64_t, int64_t) { ++n; });
  return n;
}

void HashGrid::build(const MeasurementPoints& mps, std::span<const float> radius,
                     tbb::task_arena& arena) {
  const std::vector<MeasurementPoint>& pts = mps.points;
  const size_t n = pts.size();
  if (radius.size() != n) throw std::invalid_argument("HashGrid::build: one radius per point");
  stats_ = HashGridStats{};
  large_.clear();
  keys_.resize(n);
  lo_ = vec3(kInfinity);
  hi_ = vec3(-kInfinity);

  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, kGrain),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t j = r.begin(); j != r.end(); ++j)
                          keys_[j] = hitKeyOf(pts[j], radius[j]);
                      });
    // Deterministic reduction: the radius sum is in floating point, and the cell size (hence
    // every candidate list) must not depend on the thread count.
    const PointSummary summary = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<size_t>(0, n, kGrain), PointSummary{},
        [&](const tbb::blocked_range<size_t>& r, PointSummary s) {
          for (size_t j = r.begin(); j != r.end(); ++j) {
            const float rj = radius[j];
            if (!inserted(pts[j], rj)) continue;
            const dvec3 p(pts[j].hit.p);
            const double rr = static_cast<double>(rj) * (1.0 + kRadiusMargin);
            ++s.count;
            s.largest.add(rj);
            s.radiusSum += rj;
            s.lo = glm::min(s.lo, p - rr);
            s.hi = glm::max(s.hi, p + rr);
          }
          return s;
        },
        [](PointSummary a, const PointSummary& b) {
          a.join(b);
          return a;
        });
    if (summary.count == 0) return;
    if (summary.count >= (1ull << 32)) throw std::length_error("HashGrid: too many points");

    // Cell size (hash_grid.h): 2 × mean radius, grown until at most kMaxLargePoints spheres
    // are larger than kLargeRadius cells, but never below 2^-30 of the extent.
    origin_ = summary.lo;
    const dvec3 extent = summary.hi - summary.lo;
    const double maxExtent = std::max({extent.x, extent.y, extent.z});
    const double firstSmall = summary.largest.r[LargestRadii::kCount - 1];
    const double cell =
        std::max({2.0 * summary.radiusSum / static_cast<double>(summary.count),
                  firstSmall * (1.0 + kRadiusMargin) / kLargeRadius, maxExtent / kMaxCellsPerAxis});
    const double largeLimit = kLargeRadius * cell;
    cell_ = cell;
    invCell_ = 1.0 / cell;
    stats_.cellSize = static_cast<float>(cell);
    stats_.points = summary.count;
    // Float bounds rounded outwards, for the early-out test in forEachCandidate.
    for (int a = 0; a < 3; ++a) {
      lo_[a] = std::nextafter(static_cast<float>(summary.lo[a]), -kInfinity);
      hi_[a] = std::nextafter(static_cast<float>(summary.hi[a]), kInfinity);
    }

    // The large points: a sequential scan, so the list comes out in increasing index.
    auto large = [&](size_t j) {
      return static_cast<double>(radius[j]) * (1.0 + kRadiusMargin) > largeLimit;
    };
    for (size_t j = 0; j < n; ++j)
      if (inserted(pts[j], radius[j]) && large(j)) large_.push_back(static_cast<uint32_t>(j));
    stats_.largePoints = large_.size();
    auto celled = [&](size_t j) { return inserted(pts[j], radius[j]) && !large(j); };

    // Counting sort, pass 1: cells per point, prefix-summed into each point's first insertion.
    pointFirst_.resize(n + 1);
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
          for (size_t j = r.begin(); j != r.end(); ++j)
            pointFirst_[j] =
                celled(j) ? static_cast<uint32_t>(countOverlappedCells(pts[j].hit.p, radius[j]))
                          : 0u;
        });
    const uint64_t total =
        exclusiveScan(pointFirst_, n, [&](size_t i, uint32_t sum) { pointFirst_[i] = sum; });
    pointFirst_[n] = static_cast<uint32_t>(std::min<uint64_t>(total, ~0u));
    if (total >= (1ull << 32) - 1) throw std::length_error("HashGrid: too many insertions");
    stats_.insertions = total;

    // The power of two nearest above 1.5 × the insertions: 1.5–3× of them, ~2× on average.
    uint64_t tableSize = std::max<uint64_t>(2, std::bit_ceil(2 * total));
    if (tableSize / 2 >= total + total / 2 && tableSize > 2) tableSize /= 2;
    shift_ = 64 - std::countr_zero(tableSize);
    stats_.tableSize = tableSize;
    buckets_.resize(tableSize);
    bucketCount_.resize(tableSize);
    entryBucket_.resize(total);
    entries_.resize(total);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tableSize, 4 * kGrain),
                      [&](const tbb::blocked_range<size_t>& r) {
                        std::fill(bucketCount_.begin() + r.begin(), bucketCount_.begin() + r.end(),
                                  0u);
                      });

    // Pass 2: the bucket of every insertion, and the count per bucket.
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
          for (size_t j = r.begin(); j != r.end(); ++j) {
            if (!celled(j)) continue;
            uint32_t e = pointFirst_[j];
            forEachOverlappedCell(pts[j].hit.p, radius[j], [&](int64_t x, int64_t y, int64_t z) {
              const uint64_t b = bucketOf(x, y, z);
              entryBucket_[e++] = static_cast<uint32_t>(b);
              std::atomic_ref<uint32_t>(bucketCount_[b]).fetch_add(1, std::memory_order_relaxed);
            });
          }
        });
    // Pass 3: scatter, with each bucket's end (starting at its begin) as its cursor.
    exclusiveScan(bucketCount_, tableSize, [&](size_t b, uint32_t sum) {
      buckets_[b] = BucketRange{sum, sum};
    });
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
          for (size_t j = r.begin(); j != r.end(); ++j)
            for (uint32_t e = pointFirst_[j]; e < pointFirst_[j + 1]; ++e) {
              const uint32_t slot = std::atomic_ref<uint32_t>(buckets_[entryBucket_[e]].end)
                                        .fetch_add(1, std::memory_order_relaxed);
              entries_[slot] = static_cast<uint32_t>(j);
            }
        });

    // Pass 4: the scatter's order within a bucket depends on scheduling; sorting restores a
    // deterministic order, and unique drops a point whose cells collided in one bucket.
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tableSize, 4 * kGrain),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t b = r.begin(); b != r.end(); ++b) {
                          uint32_t* first = entries_.data() + buckets_[b].begin;
                          uint32_t* last = entries_.data() + buckets_[b].end;
                          if (last - first < 2) continue;
                          std::sort(first, last);
                          buckets_[b].end =
                              static_cast<uint32_t>(std::unique(first, last) - entries_.data());
                        }
                      });
  });
}

}  // namespace quartet
