// The hash grid against brute force: forEachCandidate returns a superset of the points whose
// kernel (disc) holds the query (each candidate once), and forEachHit exactly the brute-force
// hit set, for random points with zero, tiny, typical and huge radii, invalid points, and
// queries placed on sphere boundaries and on the faces of the discs' slabs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "../camera/point_record.h"
#include "gather/hash_grid.h"
#include "gather/photon_gather.h"
#include "sampling/rng.h"
#include "sampling/warp.h"

namespace quartet {
namespace {

using test::PointRecord;

struct RandomPoints {
  std::vector<PointRecord> recs;
  std::vector<float> radius;
  // As the camera pass and setKeyRadii lay them out.
  MeasurementPoints pack() const {
    std::vector<PointRecord> withRadii = recs;
    for (size_t j = 0; j < recs.size(); ++j) withRadii[j].radius = radius[j];
    return test::packPoints(withRadii);
  }
};

// n points in [offset, offset + extent]³ with a radius mixture: 10% zero, 5% tiny, 5% huge, the
// rest typical; 10% invalid; half of them curved (hit_key.h's disc thickness).
RandomPoints randomPoints(size_t n, uint64_t seed, vec3 offset, float extent) {
  Rng rng(seed);
  RandomPoints r;
  r.recs.resize(n);
  r.radius.resize(n);
  for (size_t j = 0; j < n; ++j) {
    PointRecord& m = r.recs[j];
    m.p = offset + extent * vec3(rng.uniform(), rng.uniform(), rng.uniform());
    m.ng = sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
    m.frontFace = rng.uniform() < 0.5f;
    m.deltaDepth = static_cast<int>(rng.uniform() < 0.7f ? 0 : 1 + rng.nextU32() % 3);
    m.transmits = rng.uniform() < 0.2f;
    m.valid = rng.uniform() >= 0.1f;
    // Half flat (the thinnest disc), half curved (discs up to the r/2 cap).
    if (rng.uniform() < 0.5f) m.curvature = {rng.uniform() * 20.f / extent, 0.01f * extent};
    const float u = rng.uniform();
    const float typical = 0.02f * extent * (0.5f + rng.uniform());
    r.radius[j] = u < 0.1f    ? 0.f
                  : u < 0.15f ? 1e-5f * extent
                  : u < 0.2f  ? 0.3f * extent * rng.uniform()
                              : typical;
  }
  return r;
}

bool inSphere(const PointRecord& m, float r, vec3 q) {
  const vec3 d = q - m.p;
  return m.valid && glm::dot(d, d) < r * r;
}

// Queries: uniform in the box; points on or just inside and outside random spheres (half of
// them in the sphere's tangent plane); and points inside a random disc at or just off the faces
// of its slab (hit_key.h: the grid's cells cover the disc, not the sphere).
std::vector<vec3> queries(const RandomPoints& r, size_t count, uint64_t seed, vec3 offset,
                          float extent) {
  Rng rng(seed);
  std::vector<vec3> q;
  for (size_t i = 0; i < count; ++i) {
    if (i % 3 == 0) {
      q.push_back(offset + extent * vec3(rng.uniform(), rng.uniform(), rng.uniform()));
      continue;
    }
    const size_t j = rng.nextU32() % r.recs.size();
    const vec3 ng = r.recs[j].ng;
    vec3 dir = sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
    const vec3 inPlane = dir - glm::dot(dir, ng) * ng;
    if (i % 3 == 2 && glm::length(inPlane) > 1e-3f) {
      HitKey key;
      key.setRadius(r.radius[j], r.recs[j].curvature);
      const float h = key.radius * (static_cast<float>(key.thickness) * HitKey::kThicknessUnit);
      // Factors a float apart at these coordinates (|p| ≤ 3, h ≥ 1e-3 of the radius).
      const float height = std::array<float, 3>{0.9999f, 1.f, 1.0001f}[rng.nextU32() % 3];
      const float side = rng.uniform() < 0.5f ? -1.f : 1.f;
      q.push_back(r.recs[j].p + glm::normalize(inPlane) * (r.radius[j] * 0.8f * rng.uniform()) +
                  ng * (side * height * h));
      continue;
    }
    // Half of these in the point's tangent plane, where its disc is (hit_key.h).
    if (rng.uniform() < 0.5f && glm::length(inPlane) > 1e-3f) dir = glm::normalize(inPlane);
    const float scale = std::array<float, 4>{0.5f, 0.999999f, 1.f, 1.000001f}[rng.nextU32() % 4];
    q.push_back(r.recs[j].p + dir * (r.radius[j] * scale));
  }
  return q;
}

void checkAgainstBruteForce(const RandomPoints& r, const std::vector<vec3>& qs, int threads) {
  tbb::task_arena arena(threads);
  HashGrid grid;
  const MeasurementPoints mps = r.pack();
  grid.build(mps, arena);
  const auto& pts = r.recs;
  size_t hits = 0, candidates = 0;
  Rng rng(5);
  for (const vec3& q : qs) {
    std::vector<uint32_t> cand;
    grid.forEachCandidate(q, [&](uint32_t j) { cand.push_back(j); });
    candidates += cand.size();
    std::vector<uint32_t> sorted = cand;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end())
        << "duplicate candidate";
    for (size_t j = 0; j < pts.size(); ++j) {
      if (!(pts[j].valid && keyKernelHolds(mps.keys[j], q))) continue;
      ASSERT_TRUE(std::binary_search(sorted.begin(), sorted.end(), static_cast<uint32_t>(j)))
          << "point " << j << " missing, r = " << r.radius[j];
    }

    const vec3 n = sampleUniformSphere(vec2{rng.uniform(), rng.uniform()});
    const int k = 1 + static_cast<int>(rng.nextU32() % 3);
    const int maxDepth = 2 + static_cast<int>(rng.nextU32() % 3);
    std::vector<uint32_t> found, expected;
    forEachHit(grid, mps, q, n, k, maxDepth, [&](uint32_t j) { found.push_back(j); });
    std::sort(found.begin(), found.end());  // forEachHit goes level by level
    for (size_t j = 0; j < pts.size(); ++j)
      if (inHitSet(mps, j, q, n, k, maxDepth)) expected.push_back(static_cast<uint32_t>(j));
    ASSERT_EQ(found, expected);
    hits += expected.size();
  }
  EXPECT_GT(hits, qs.size() / 20);  // the queries do test something (thin discs hit rarely)
  // Candidates stay a small multiple of the true sphere count: the cells are not degenerate.
  size_t inside = 0;
  for (const vec3& q : qs)
    for (size_t j = 0; j < pts.size(); ++j) inside += inSphere(pts[j], r.radius[j], q);
  EXPECT_LT(candidates, 20 * inside + qs.size());
}

TEST(HashGrid, CandidatesContainBruteForceAndHitsEqualIt) {
  const vec3 offset(-1.f, 2.f, 0.5f);
  const RandomPoints r = randomPoints(3000, 1, offset, 2.f);
  checkAgainstBruteForce(r, queries(r, 4000, 2, offset, 2.f), 2);
}

TEST(HashGrid, FarFromTheOriginWithTinyRadii) {
  // 1e4 units away, points 1e-3 apart: float spacing there is ~1e-3 / 1000.
  const vec3 offset(1e4f, -2e4f, 3e4f);
  RandomPoints r = randomPoints(2000, 3, offset, 0.05f);
  checkAgainstBruteForce(r, queries(r, 3000, 4, offset, 0.05f), 2);
}

TEST(HashGrid, EqualRadiiAndSingleThread) {
  RandomPoints r = randomPoints(2000, 6, vec3(0.f), 1.f);
  for (float& x : r.radius) x = 0.03f;
  checkAgainstBruteForce(r, queries(r, 3000, 7, vec3(0.f), 1.f), 1);
  tbb::task_arena arena(1);
  HashGrid grid;
  grid.build(r.pack(), arena);
  // Cell = 2r: a sphere overlaps at most 8 cells.
  EXPECT_NEAR(grid.stats().cellSize, 0.06f, 1e-6f);
  EXPECT_EQ(grid.stats().levels, 1u);
  EXPECT_LE(grid.stats().insertions, 8 * grid.stats().points);
  EXPECT_GE(4 * grid.stats().tableSize, 3 * grid.stats().insertions);  // ≥ 0.75×
  EXPECT_LE(2 * grid.stats().tableSize, 3 * grid.stats().insertions);  // ≤ 1.5×
  // A NaN photon position (a degenerate path upstream) finds nothing rather than a random cell.
  int nanCandidates = 0;
  grid.forEachCandidate(vec3(std::nanf(""), 0.5f, 0.5f), [&](uint32_t) { ++nanCandidates; });
  EXPECT_EQ(nanCandidates, 0);
}

TEST(HashGrid, OneHugeRadiusDoesNotBlowUpTheGrid) {
  RandomPoints r = randomPoints(4000, 8, vec3(0.f), 1.f);
  for (float& x : r.radius) x = 0.01f;
  r.radius[17] = 5.f;  // covers everything
  r.recs[17].valid = true;
  checkAgainstBruteForce(r, queries(r, 2000, 9, vec3(0.f), 1.f), 2);
  tbb::task_arena arena(2);
  HashGrid grid;
  grid.build(r.pack(), arena);
  // Two levels: the typical spheres in cells of 2 × the mean radius, the huge one in the level
  // whose cell is at least its diameter (8 cells at most, like every other sphere).
  EXPECT_EQ(grid.stats().levels, 2u);
  EXPECT_GE(std::ldexp(grid.stats().cellSize, static_cast<int>(grid.stats().topLevel)), 10.f);
  EXPECT_LE(grid.stats().insertions, 8 * grid.stats().points);
  EXPECT_LT(grid.stats().cellSize, 0.03f);  // sized by the typical sphere, not the huge one
}

// As in the glass-mirror-room hard scene: most points small, a few hundred seen through a curved
// mirror with radii 10–100× larger, spread over the whole scene. One cell size either fills each
// cell with small points (sized for the large) or inserts the large ones into thousands of cells;
// the levels keep both the candidates per query and the insertions per point bounded.
TEST(HashGrid, MagnifiedFootprintsKeepCandidatesFew) {
  RandomPoints r = randomPoints(20000, 14, vec3(0.f), 1.f);
  Rng rng(15);
  for (size_t j = 0; j < r.radius.size(); ++j) {
    r.recs[j].valid = true;
    r.radius[j] = j % 50 == 0 ? 0.05f + 0.25f * rng.uniform() : 0.003f + 0.002f * rng.uniform();
  }
  checkAgainstBruteForce(r, queries(r, 3000, 16, vec3(0.f), 1.f), 2);
  tbb::task_arena arena(2);
  HashGrid grid;
  grid.build(r.pack(), arena);
  EXPECT_GE(grid.stats().levels, 4u);
  EXPECT_LE(grid.stats().insertions, 8 * grid.stats().points);
  // Uniform queries: a small sphere holds one with probability ~ (4/3)π(0.004)³ per point, so
  // almost every true hit is a large sphere (~ 400 × (4/3)π 0.175³ ≈ 9 of them); a cell sized
  // by the large ones would also hand over ~ 20000 × 0.35³ ≈ 860 small points per query.
  Rng q(17);
  size_t candidates = 0, inside = 0;
  const int count = 2000;
  for (int i = 0; i < count; ++i) {
    const vec3 p(q.uniform(), q.uniform(), q.uniform());
    grid.forEachCandidate(p, [&](uint32_t) { ++candidates; });
    for (size_t j = 0; j < r.radius.size(); ++j) inside += inSphere(r.recs[j], r.radius[j], p);
  }
  // Within a level r ∈ (c/4, c/2]: the spheres overlapping a photon's cell have their centres in
  // a (c + 2r)³ box, (c + 2r)³ / (4/3 π r³) = 15–52 times the spheres holding it for points
  // filling space (fewer on surfaces, 5–11 times in 2D); this mixture measures ~10.
  EXPECT_LT(candidates, 20 * inside + count);
  EXPECT_LT(candidates / count, 150u);
}

TEST(HashGrid, SameCandidateOrderWhateverTheThreadCount) {
  const RandomPoints r = randomPoints(5000, 10, vec3(0.f), 1.f);
  tbb::task_arena one(1), two(2);
  HashGrid a, b;
  a.build(r.pack(), one);
  b.build(r.pack(), two);
  EXPECT_EQ(a.stats().cellSize, b.stats().cellSize);
  for (const vec3& q : queries(r, 2000, 11, vec3(0.f), 1.f)) {
    std::vector<uint32_t> ca, cb;
    a.forEachCandidate(q, [&](uint32_t j) { ca.push_back(j); });
    b.forEachCandidate(q, [&](uint32_t j) { cb.push_back(j); });
    ASSERT_EQ(ca, cb);
  }
}

TEST(HashGrid, NoValidPointsMeansNoCandidates) {
  RandomPoints r = randomPoints(100, 12, vec3(0.f), 1.f);
  for (PointRecord& m : r.recs) m.valid = false;
  tbb::task_arena arena(2);
  HashGrid grid;
  grid.build(r.pack(), arena);
  EXPECT_EQ(grid.stats().points, 0u);
  int calls = 0;
  grid.forEachCandidate(vec3(0.5f), [&](uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);

  // Rebuilding the same object with valid points works (buffers are reused).
  for (PointRecord& m : r.recs) m.valid = true;
  grid.build(r.pack(), arena);
  EXPECT_GT(grid.stats().points, 0u);
  checkAgainstBruteForce(r, queries(r, 500, 13, vec3(0.f), 1.f), 2);
}

// Flat discs (κ = 0: h = r/20) on an axis-aligned plane: the slab keeps a disc out of the cell
// layers above and below its plane, so it lands in the ~(1 + 2r/c)² = 2.25 cells of its own
// layer (r/c = 1/4 at level 1 here) instead of the cells of two layers its sphere overlaps.
// Measured 2.2 per point with the slab test and 3.5 without it, so the bound 2.8 fails if the
// slab test is dropped.
TEST(HashGrid, FlatDiscsOnAPlaneAreInsertedIntoTheirOwnLayerOfCells) {
  Rng rng(9);
  std::vector<PointRecord> recs(4000);
  std::vector<float> radius(recs.size(), 0.01f);
  for (PointRecord& m : recs) {
    m.p = vec3(rng.uniform(), rng.uniform(), 0.3f + 0.001f * rng.uniform());
    m.ng = vec3(0.f, 0.f, 1.f);
    m.valid = true;
  }
  // The grid's origin is the lowest sphere's bottom: a point at z = 0 puts a boundary between
  // cell layers (at −0.01 + 0.04 k) at z = 0.31, which every sphere of the plane crosses and
  // no disc (h = 5e-4) reaches.
  recs[0].p.z = 0.f;
  const RandomPoints r{recs, radius};
  tbb::task_arena arena(2);
  HashGrid grid;
  grid.build(r.pack(), arena);
  const double perPoint = double(grid.stats().insertions) / double(grid.stats().points);
  EXPECT_LT(perPoint, 2.8) << perPoint;
  EXPECT_GE(perPoint, 1.0);
}

}  // namespace
}  // namespace quartet
