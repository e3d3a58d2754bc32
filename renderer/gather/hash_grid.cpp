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

bool inserted(const HitKey& k) {
  return k.valid && k.radius > 0.f && std::isfinite(k.radius);
}

// The lowest level k whose cell c_0 · 2^k is at least the enlarged diameter 2·rr.
int levelOf(double rr, double c0) {
  const double q = 2.0 * rr / c0;
  if (q <= 1.0) return 0;
  int e = 0;
  const double m = std::frexp(q, &e);  // q = m · 2^e, m in [0.5, 1)
  const int k = m == 0.5 ? e - 1 : e;
  return std::min(k, HashGrid::kMaxLevels - 1);
}

// Exclusive prefix sum of count(0..n): calls write(i, Σ_{i' < i} count(i')) for every i, returns
// the total. Integer sums: the same result for any split, hence any thread count.
template <class Count, class Write>
uint64_t exclusiveScan(size_t n, Count&& count, Write&& write) {
  return tbb::parallel_scan(
      tbb::blocked_range<size_t>(0, n, 4 * kGrain), uint64_t{0},
      [&](const tbb::blocked_range<size_t>& r, uint64_t sum, bool final) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const uint64_t c = count(i);
          if (final) write(i, static_cast<uint32_t>(sum));
          sum += c;
        }
        return sum;
      },
      [](uint64_t a, uint64_t b) { return a + b; });
}

}  // namespace

struct HashGrid::PointSummary {
  uint64_t count = 0;
  double radiusSum = 0.0;
  dvec3 lo{std::numeric_limits<double>::infinity()};
  dvec3 hi{-std::numeric_limits<double>::infinity()};
  void join(const PointSummary& o) {
    count += o.count;
    radiusSum += o.radiusSum;
    lo = glm::min(lo, o.lo);
    hi = glm::max(hi, o.hi);
  }
};

// Per level: points, insertions and the bounds of the enlarged spheres. Integer sums and
// min/max, so any reduction order gives the same result.
struct HashGrid::LevelSummary {
  std::array<uint64_t, HashGrid::kMaxLevels> points{}, insertions{};
  std::array<dvec3, HashGrid::kMaxLevels> lo, hi;
  LevelSummary() {
    lo.fill(dvec3(std::numeric_limits<double>::infinity()));
    hi.fill(dvec3(-std::numeric_limits<double>::infinity()));
  }
  void join(const LevelSummary& o) {
    for (int k = 0; k < HashGrid::kMaxLevels; ++k) {
      points[k] += o.points[k];
      insertions[k] += o.insertions[k];
      lo[k] = glm::min(lo[k], o.lo[k]);
      hi[k] = glm::max(hi[k], o.hi[k]);
    }
  }
};

// The cells a key's kernel overlaps: those that meet both its enlarged sphere and its enlarged
// slab |(y − p)·n| < h (hit_key.h: the kernel is the disc where the two meet). Both tests are
// exact for a box grown by kCellSlack, so their conjunction keeps every cell holding a photon
// the exact test accepts; the slab drops the cells a thin disc only passes near (on an
// axis-aligned wall about half of its sphere's 4–8), which saves memory and candidates.
template <class OnCell>
void HashGrid::forEachOverlappedCell(const Level& level, const HitKey& key, OnCell&& onCell) const {
  const double rr = static_cast<double>(key.radius) * (1.0 + kRadiusMargin);
  const double h = static_cast<double>(key.radius) *
                   (static_cast<double>(key.thickness) * HitKey::kThicknessUnit);
  const double hh = h * (1.0 + kRadiusMargin) + rr * kRadiusMargin;  // float rounding of d·n
  const dvec3 pd(key.p), n(key.facingNormal);
  const double half = (0.5 + kCellSlack) * level.cell;
  const double slabReach = hh + half * (std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z));
  int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = cellCoord(level, pd[a] - rr, a);
    hi[a] = cellCoord(level, pd[a] + rr, a);
  }
  // Squared distance from p to the cell along one axis, the cell grown by kCellSlack; the
  // offset of the cell's centre from p along one axis.
  auto axisDistance2 = [&](int a, int64_t i) {
    const double cellLo = origin_[a] + (static_cast<double>(i) - kCellSlack) * level.cell;
    const double cellHi = origin_[a] + (static_cast<double>(i) + 1.0 + kCellSlack) * level.cell;
    const double d = std::max({0.0, cellLo - pd[a], pd[a] - cellHi});
    return d * d;
  };
  auto centreOffset = [&](int a, int64_t i) {
    return origin_[a] + (static_cast<double>(i) + 0.5) * level.cell - pd[a];
  };
  const double r2 = rr * rr;
  for (int64_t z = lo[2]; z <= hi[2]; ++z) {
    const double dz = axisDistance2(2, z);
    if (dz > r2) continue;
    const double sz = n.z * centreOffset(2, z);
    for (int64_t y = lo[1]; y <= hi[1]; ++y) {
      const double dyz = dz + axisDistance2(1, y);
      if (dyz > r2) continue;
      const double syz = sz + n.y * centreOffset(1, y);
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
        if (dyz + axisDistance2(0, x) <= r2 &&
            std::fabs(syz + n.x * centreOffset(0, x)) <= slabReach)
          onCell(x, y, z);
    }
  }
}

uint64_t HashGrid::countOverlappedCells(const Level& level, const HitKey& key) const {
  uint64_t n = 0;
  forEachOverlappedCell(level, key, [&](int64_t, int64_t, int64_t) { ++n; });
  return n;
}

void HashGrid::build(const MeasurementPoints& mps, tbb::task_arena& arena) {
  const std::span<const HitKey> keys(mps.keys.data(), mps.keys.size());
  stats_ = HashGridStats{};
  levels_.clear();
  arena.execute([&] {
    const PointSummary summary = summarize(keys);
    if (summary.count == 0) return;
    if (summary.count >= (1ull << 32)) throw std::length_error("HashGrid: too many points");
    const std::array<Level, kMaxLevels> all = chooseCells(summary);
    const LevelSummary perLevel = assignLevels(keys, all);
    layOutLevels(perLevel, all);
    fillBuckets(keys);
  });
}

// Deterministic reduction: the radius sum is in floating point, and the cell size (hence every
// candidate list) must not depend on the thread count.
HashGrid::PointSummary HashGrid::summarize(std::span<const HitKey> keys) const {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, keys.size(), kGrain), PointSummary{},
      [&](const tbb::blocked_range<size_t>& r, PointSummary s) {
        for (size_t j = r.begin(); j != r.end(); ++j) {
          if (!inserted(keys[j])) continue;
          const float rj = keys[j].radius;
          const dvec3 p(keys[j].p);
          const double rr = static_cast<double>(rj) * (1.0 + kRadiusMargin);
          ++s.count;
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
}

// c_0 (hash_grid.h): 2 × mean radius, but never below 2^-30 of the extent, so that level 30's
// cell covers the extent and floor((x − origin)/cell) stays exact enough. Every level k's cell
// c_0 · 2^k; sets origin_.
std::array<HashGrid::Level, HashGrid::kMaxLevels> HashGrid::chooseCells(
    const PointSummary& summary) {
  origin_ = summary.lo;
  const dvec3 extent = summary.hi - summary.lo;
  const double maxExtent = std::max({extent.x, extent.y, extent.z});
  const double c0 = std::max(2.0 * summary.radiusSum / static_cast<double>(summary.count),
                             maxExtent / kMaxCellsPerAxis);
  stats_.cellSize = static_cast<float>(c0);
  stats_.points = summary.count;
  std::array<Level, kMaxLevels> all;
  for (int k = 0; k < kMaxLevels; ++k) {
    all[k].cell = std::ldexp(c0, k);
    all[k].invCell = 1.0 / all[k].cell;
    all[k].index = static_cast<uint32_t>(k);
  }
  return all;
}

// Counting sort, pass 1: each point's level (pointLevel_); per level the points, the insertions
// (cells overlapped) and the bounds.
HashGrid::LevelSummary HashGrid::assignLevels(std::span<const HitKey> keys,
                                              const std::array<Level, kMaxLevels>& all) {
  pointLevel_.resize(keys.size());
  const double c0 = all[0].cell;
  const LevelSummary perLevel = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, keys.size(), kGrain), LevelSummary{},
      [&](const tbb::blocked_range<size_t>& r, LevelSummary s) {
        for (size_t j = r.begin(); j != r.end(); ++j) {
          if (!inserted(keys[j])) continue;
          const float rj = keys[j].radius;
          const double rr = static_cast<double>(rj) * (1.0 + kRadiusMargin);
          const int k = levelOf(rr, c0);
          pointLevel_[j] = static_cast<uint8_t>(k);
          const dvec3 p(keys[j].p);
          ++s.points[k];
          s.insertions[k] += countOverlappedCells(all[k], keys[j]);
          s.lo[k] = glm::min(s.lo[k], p - rr);
          s.hi[k] = glm::max(s.hi[k], p + rr);
        }
        return s;
      },
      [](LevelSummary a, const LevelSummary& b) {
        a.join(b);
        return a;
      });
  uint64_t total = 0;
  for (uint64_t ins : perLevel.insertions) total += ins;
  if (total >= (1ull << 32) - 1) throw std::length_error("HashGrid: too many insertions");
  stats_.insertions = total;
  return perLevel;
}

// Each non-empty level's table: the power of two nearest above 0.75 × its insertions (0.75–1.5×
// of them, ~1× on average), laid out one after another. At ~1 insertion per bucket a query meets
// ~1 other cell's entries besides its own, which the exact test rejects; a table twice as large
// cost 4 B more per insertion, against the ≤ 300 B per pixel memory budget, for a light pass
// measured no faster (docs/performance.md).
void HashGrid::layOutLevels(const LevelSummary& perLevel,
                            const std::array<Level, kMaxLevels>& all) {
  uint64_t tableSize = 0;
  for (int k = 0; k < kMaxLevels; ++k) {
    if (perLevel.points[k] == 0) continue;
    Level level = all[k];
    const uint64_t ins = perLevel.insertions[k];
    uint64_t size = std::max<uint64_t>(2, std::bit_ceil(ins));
    if (size / 2 >= ins - ins / 4 && size > 2) size /= 2;
    level.shift = 64 - std::countr_zero(size);
    level.tableBegin = tableSize;
    tableSize += size;
    // Float bounds rounded outwards, for the early-out test in forEachCandidate.
    for (int a = 0; a < 3; ++a) {
      level.lo[a] = std::nextafter(static_cast<float>(perLevel.lo[k][a]), -kInfinity);
      level.hi[a] = std::nextafter(static_cast<float>(perLevel.hi[k][a]), kInfinity);
    }
    levels_.push_back(level);
    stats_.topLevel = static_cast<uint32_t>(k);
  }
  if (tableSize >= (1ull << 32)) throw std::length_error("HashGrid: table too large");
  stats_.levels = static_cast<uint32_t>(levels_.size());
  stats_.tableSize = tableSize;
}

// Pass 2: the count per bucket; pass 3: inclusive prefix sums (each bucket's end); pass 4:
// scatter, each bucket's cursor counting down from its end to its begin, each point's cells found
// again rather than stored (a few cells per point; stored buckets cost 4 B per insertion); pass
// 5: the scatter's order within a bucket depends on scheduling, so sorting restores a
// deterministic order, and unique drops a point whose cells collided in one bucket (its place at
// the bucket's end marked kDropped).
void HashGrid::fillBuckets(std::span<const HitKey> keys) {
  const uint64_t tableSize = stats_.tableSize;
  const size_t n = keys.size();
  // levelSlot[k]: position of level k in levels_.
  std::array<int, kMaxLevels> levelSlot{};
  for (size_t i = 0; i < levels_.size(); ++i) levelSlot[levels_[i].index] = static_cast<int>(i);
  bucketStart_.resize(tableSize + 1);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tableSize, 16 * kGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::fill(bucketStart_.begin() + r.begin(), bucketStart_.begin() + r.end(),
                                0u);
                    });
  bucketStart_[tableSize] = static_cast<uint32_t>(stats_.insertions);
  entries_.resize(stats_.insertions);  // every slot written by the scatter
  auto forEachBucket = [&](size_t j, auto&& onBucket) {
    if (!inserted(keys[j])) return;
    const Level& level = levels_[levelSlot[pointLevel_[j]]];
    forEachOverlappedCell(level, keys[j], [&](int64_t x, int64_t y, int64_t z) {
      onBucket(bucketOf(level, x, y, z));
    });
  };
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t j = r.begin(); j != r.end(); ++j)
          forEachBucket(j, [&](uint64_t b) {
            std::atomic_ref<uint32_t>(bucketStart_[b]).fetch_add(1, std::memory_order_relaxed);
          });
      });
  // exclusiveScan reads a bucket's count before it writes it: sum + count is its end.
  exclusiveScan(
      tableSize, [&](size_t b) { return bucketStart_[b]; },
      [&](size_t b, uint32_t sum) { bucketStart_[b] += sum; });
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, n, kGrain), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t j = r.begin(); j != r.end(); ++j)
          forEachBucket(j, [&](uint64_t b) {
            const uint32_t slot =
                std::atomic_ref<uint32_t>(bucketStart_[b]).fetch_sub(1, std::memory_order_relaxed) -
                1;
            entries_[slot] = static_cast<uint32_t>(j);
          });
      });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, tableSize, 4 * kGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t b = r.begin(); b != r.end(); ++b) {
                        uint32_t* first = entries_.data() + bucketStart_[b];
                        uint32_t* last = entries_.data() + bucketStart_[b + 1];
                        if (last - first < 2) continue;
                        std::sort(first, last);
                        std::fill(std::unique(first, last), last, kDropped);
                      }
                    });
}

}  // namespace quartet
