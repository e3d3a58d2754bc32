// The camera pass: measurement points on the right surfaces with the right delta depth, weight
// and footprint; light seen through delta bounces; maxDepth as scattering events; identical
// results whatever the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "camera/ray_differential.h"
#include "camera_test_util.h"

namespace quartet {
namespace {

using test::LoadedScene;
using test::runPass;

CameraPassSettings smallImage(int w, int h, int maxDepth = 16) {
  CameraPassSettings s;
  s.width = w;
  s.height = h;
  s.seed = 7;
  s.maxDepth = maxDepth;
  s.footprints = true;
  return s;
}

// Film position of the camera ray through world point p (inverse of Camera::generateRay).
vec2 filmPositionOf(const Camera& c, vec3 p, float aspect) {
  const vec3 d = p - c.position;
  const float tanHalf = std::tan(0.5f * c.yfov);
  const float x = glm::dot(d, c.right) / glm::dot(d, c.forward) / (tanHalf * aspect);
  const float y = glm::dot(d, c.up) / glm::dot(d, c.forward) / tanHalf;
  return vec2(0.5f * (x + 1.f), 0.5f * (1.f - y));
}

// Half the larger central finite difference of the delta-chain end point per pixel, or −1 when
// the four offset paths do not all end on the plane of `end` after the same delta depth.
float finiteDifferenceFootprint(const LoadedScene& s, vec2 film, int w, int h,
                                const test::PointRecord& end, int deltaDepth, float deltaPixels) {
  const float aspect = static_cast<float>(w) / h;
  vec3 ends[4];
  const vec2 offsets[4] = {{deltaPixels / w, 0.f},
                           {-deltaPixels / w, 0.f},
                           {0.f, deltaPixels / h},
                           {0.f, -deltaPixels / h}};
  for (int i = 0; i < 4; ++i) {
    test::DeltaChainEnd e = test::traceDeltaChain(s, film + offsets[i], aspect);
    if (!e.ok || e.deltaDepth != deltaDepth) return -1.f;
    if (glm::dot(e.hit.ng, end.ng) < 0.9999f) return -1.f;
    if (std::fabs(glm::dot(e.hit.p - end.p, end.ng)) > 1e-4f) return -1.f;
    ends[i] = e.hit.p;
  }
  const float dx = glm::length(ends[0] - ends[1]) / (2.f * deltaPixels);
  const float dy = glm::length(ends[2] - ends[3]) / (2.f * deltaPixels);
  return 0.5f * std::max(dx, dy);
}

// The box does not quite fill the camera's view: a thin ring of pixels looks past its front
// edges into the void. Every pixel whose camera ray hits the box must have a point, the others
// must be counted as escaped.
TEST(CameraPass, CornellBoxPointsAreDirectHitsOnSurfaces) {
  LoadedScene s("cornell-box.gltf");
  const int w = 48, h = 40;
  const CameraPassSettings settings = smallImage(w, h);
  const MeasurementPoints mp = runPass(s, settings, 0);
  const size_t n = static_cast<size_t>(w) * h;
  ASSERT_EQ(mp.size(), n);
  EXPECT_EQ(mp.counters.valid + mp.counters.escaped, n);
  EXPECT_LT(mp.counters.escaped, n / 4);
  EXPECT_EQ(mp.counters.droppedNonFinite, 0u);
  const float aspect = static_cast<float>(w) / h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t j = static_cast<size_t>(y) * w + x;
      const test::PointRecord m = test::pointRecord(mp, j);
      RayHit primary;
      const bool hits = s.bvh.intersect(
          s.camera.generateRay(cameraPassFilmPosition(7, 0, x, y, w, h), aspect), &primary);
      ASSERT_EQ(m.valid, hits) << x << "," << y;
      if (!hits) {
        EXPECT_EQ(mp.direct[j], vec3(0.f));
        continue;
      }
      EXPECT_EQ(m.deltaDepth, 0);
      EXPECT_EQ(m.weight, vec3(1.f));
      EXPECT_GT(m.footprint, 0.f);
      EXPECT_TRUE(std::isfinite(m.footprint));
      EXPECT_NEAR(glm::length(m.wo), 1.f, 1e-5f);
      // The camera sees x_j first: re-intersecting from the camera towards it lands on it.
      const vec3 toPoint = m.p - s.camera.position;
      const float dist = glm::length(toPoint);
      EXPECT_NEAR(glm::dot(m.wo, -toPoint / dist), 1.f, 1e-5f);
      Ray ray{s.camera.position, toPoint / dist};
      RayHit rh;
      ASSERT_TRUE(s.bvh.intersect(ray, &rh));
      EXPECT_NEAR(rh.t, dist, 1e-4f * dist) << x << "," << y;
      EXPECT_NEAR(primary.t, dist, 1e-4f * dist) << x << "," << y;
      // And the film position it comes from lies inside its own pixel.
      const vec2 film = filmPositionOf(s.camera, m.p, aspect);
      EXPECT_EQ(static_cast<int>(film.x * w), x);
      EXPECT_EQ(static_cast<int>(film.y * h), y);
    }
}

// For a direct hit on a plane the differential is exact to first order: the footprint must
// match central finite differences of the hit point (0.02 px apart, so the plane is the same).
TEST(CameraPass, DirectFootprintMatchesFiniteDifferencesAndGrowsWithDistance) {
  LoadedScene s("cornell-box.gltf");
  const int w = 40, h = 40;
  const MeasurementPoints mp = runPass(s, smallImage(w, h), 3);
  int compared = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const test::PointRecord m = test::pointRecord(mp, static_cast<size_t>(y) * w + x);
      if (!m.valid) continue;
      if (std::fabs(glm::dot(m.wo, m.ng)) < 0.1f) continue;  // grazing: clamped on purpose
      const vec2 film = cameraPassFilmPosition(7, 3, x, y, w, h);
      const float fd = finiteDifferenceFootprint(s, film, w, h, m, 0, 0.02f);
      if (fd < 0.f) continue;  // an offset ray crossed onto another surface
      ++compared;
      EXPECT_NEAR(m.footprint, fd, 0.01f * fd) << x << "," << y;
    }
  EXPECT_GT(compared, w * h * 3 / 4);

  // Moving the camera back along its axis scales the footprint on the back wall with the
  // distance (near-perpendicular hit: footprint ≈ tan(fov/2)/h × distance). The pixel is the
  // one that sees a fixed point of the back wall above the tall block.
  const float tanHalf = std::tan(0.5f * s.camera.yfov);
  float previous = 0.f;
  for (float back : {0.f, 0.4f, 1.2f}) {
    LoadedScene moved("cornell-box.gltf");
    moved.camera.position -= back * moved.camera.forward;
    const int size = 33;
    const MeasurementPoints c = runPass(moved, smallImage(size, size), 0);
    const vec2 film = filmPositionOf(moved.camera, vec3(0.278f, 0.45f, 0.559f), 1.f);
    const test::PointRecord m = test::pointRecord(
        c, static_cast<int>(film.y * size) * size + static_cast<int>(film.x * size));
    ASSERT_TRUE(m.valid);
    const float dist = glm::length(m.p - moved.camera.position);
    const float cosine = std::fabs(glm::dot(m.wo, m.ng));
    ASSERT_GT(cosine, 0.98f);
    // Off-axis by < 8°: the slant and the direction's derivative change the footprint by a
    // few percent, inside a 5% band.
    EXPECT_NEAR(m.footprint, tanHalf / size * dist, 0.05f * tanHalf / size * dist);
    EXPECT_GT(m.footprint, previous);
    previous = m.footprint;
  }
}

TEST(CameraPass, CornellSpheresMirrorAndGlass) {
  LoadedScene s("cornell-spheres.gltf");
  const int w = 64, h = 64;
  const float aspect = 1.f;
  const MeasurementPoints mp = runPass(s, smallImage(w, h), 1);
  EXPECT_EQ(mp.counters.droppedNonFinite, 0u);
  int mirrorPixels = 0, mirrorEscapes = 0, glassPixels = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // A pixel "sees" a sphere when its four corners all hit it first, whatever the jitter.
      std::string first;
      bool same = true;
      for (int c = 0; c < 4; ++c) {
        const vec2 film((x + (c & 1) * 0.999f) / w, (y + (c >> 1) * 0.999f) / h);
        const Ray ray = s.camera.generateRay(film, aspect);
        RayHit rh;
        std::string name =
            s.bvh.intersect(ray, &rh) ? s.materialName(makeSurfaceHit(s.scene, ray, rh)) : "";
        if (c == 0) first = name;
        same = same && name == first;
      }
      if (!same) continue;
      const test::PointRecord m = test::pointRecord(mp, static_cast<size_t>(y) * w + x);
      if (first == "mirror") {
        if (!m.valid) {
          ++mirrorEscapes;  // reflected out through the box's open front
          continue;
        }
        ++mirrorPixels;
        EXPECT_GE(m.deltaDepth, 1);
        EXPECT_NE(s.materialName(m), "mirror");
        EXPECT_TRUE(isFinite(m.weight));
        EXPECT_GT(m.weight.x, 0.f);
        EXPECT_LE(maxComponent(m.weight), 1.f);
      } else if (first == "glass") {
        if (!m.valid) continue;  // e.g. a chain of internal reflections past maxDepth
        ++glassPixels;
        EXPECT_GE(m.deltaDepth, 1);
        EXPECT_NE(s.materialName(m), "glass");
        EXPECT_TRUE(isFinite(m.weight));
        // Fresnel picks the lobe, so each dielectric bounce weighs f/pdf = 1 for reflection and
        // 1/η² (in) or η² (out) for refraction (Radiance mode): a point outside colourless glass
        // gets W = 1 up to rounding, never more; energy lost to the other lobe shows as the
        // probability of the other path.
        EXPECT_GT(maxComponent(m.weight), 0.f);
        EXPECT_LE(maxComponent(m.weight), 1.f + 1e-5f);
        EXPECT_TRUE(std::isfinite(m.footprint));
        EXPECT_GT(m.footprint, 0.f);
      } else if (!first.empty()) {
        EXPECT_EQ(m.deltaDepth, 0);
      }
    }
  EXPECT_GT(mirrorPixels, 20);
  EXPECT_LT(mirrorEscapes, mirrorPixels / 4);
  EXPECT_GT(glassPixels, 20);
}

// Footprints through a curved mirror and through both refractions of the glass sphere agree
// with finite differences of independently traced delta chains: this checks the reflection and
// refraction differentials and the shading-normal derivative.
TEST(CameraPass, DeltaFootprintsMatchFiniteDifferences) {
  LoadedScene s("cornell-spheres.gltf");
  const int w = 64, h = 64;
  const MeasurementPoints mp = runPass(s, smallImage(w, h), 2);
  int compared[2] = {0, 0}, agreed[2] = {0, 0};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const test::PointRecord m = test::pointRecord(mp, static_cast<size_t>(y) * w + x);
      if (!m.valid || m.deltaDepth == 0) continue;
      const vec2 film = cameraPassFilmPosition(7, 2, x, y, w, h);
      // Retrace the chain; only chains the forced-refraction tracer reproduces compare.
      test::DeltaChainEnd e = test::traceDeltaChain(s, film, 1.f);
      if (!e.ok || e.deltaDepth != m.deltaDepth || glm::length(e.hit.p - m.p) > 1e-4f) continue;
      if (std::fabs(glm::dot(m.wo, m.ng)) < 0.1f) continue;
      const float fd = finiteDifferenceFootprint(s, film, w, h, m, m.deltaDepth, 0.02f);
      if (fd < 0.f) continue;
      const int kind = m.deltaDepth == 1 ? 0 : 1;  // mirror vs through glass
      ++compared[kind];
      agreed[kind] += std::fabs(m.footprint - fd) <= 0.03f * fd;
      EXPECT_GT(m.footprint, 0.f);
    }
  // Offsets 0.02 px apart can still straddle an edge of the tessellated spheres, where the
  // interpolated normal's derivative jumps: allow a few such pixels.
  for (int kind = 0; kind < 2; ++kind) {
    EXPECT_GT(compared[kind], 15) << kind;
    EXPECT_GE(agreed[kind], compared[kind] * 9 / 10) << kind;
  }
}

TEST(CameraPass, MaxDepthCountsScatteringEvents) {
  LoadedScene s("cornell-spheres.gltf");
  const int w = 128, h = 128;  // the light's reflection in the mirror is a few pixels wide
  CameraPassSettings photons = smallImage(w, h);
  photons.directLight = DirectLight::Photons;  // direct = emission only
  const MeasurementPoints full = runPass(s, photons, 0);

  // Light seen through delta bounces (the light in the mirror) reaches `direct`.
  double throughDelta = 0.0;
  for (size_t j = 0; j < full.size(); ++j)
    if (full.valid(j) && full.keys[j].deltaDepth >= 1) throughDelta += luminance(full.direct[j]);
  EXPECT_GT(throughDelta, 0.0);

  // maxDepth 0: emission seen directly only, no measurement point can receive a photon.
  photons.maxDepth = 0;
  const MeasurementPoints zero = runPass(s, photons, 0);
  EXPECT_EQ(zero.counters.valid, 0u);
  for (size_t j = 0; j < zero.size(); ++j) {
    EXPECT_FALSE(zero.valid(j));
    const vec3 expected = full.keys[j].deltaDepth == 0 ? full.direct[j] : vec3(0.f);
    EXPECT_EQ(zero.direct[j], expected) << j;
  }

  // maxDepth 1: points behind one delta bounce need 2 events and are invalid; the light seen
  // in the mirror (1 event) still counts.
  photons.maxDepth = 1;
  const MeasurementPoints one = runPass(s, photons, 0);
  for (size_t j = 0; j < one.size(); ++j) {
    const test::PointRecord f = test::pointRecord(full, j);
    if (!f.valid) continue;
    EXPECT_EQ(one.valid(j), f.deltaDepth == 0) << j;
    if (f.deltaDepth <= 1) {
      EXPECT_EQ(one.direct[j], full.direct[j]) << j;
    }
  }
}

// The three records bit for bit (the material constants are the scene's, the same in both).
bool samePoint(const MeasurementPoints& a, const MeasurementPoints& b, size_t j) {
  auto bits = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof(x)) == 0; };
  return bits(a.keys[j], b.keys[j]) && bits(a.points[j], b.points[j]) &&
         bits(a.footprints[j], b.footprints[j]);
}

TEST(CameraPass, IdenticalWhateverTheThreadCount) {
  LoadedScene s("cornell-spheres.gltf");
  const CameraPassSettings settings = smallImage(40, 24);  // partial tiles too
  const MeasurementPoints a = runPass(s, settings, 5, 1);
  const MeasurementPoints b = runPass(s, settings, 5, 2);
  ASSERT_EQ(a.size(), b.size());
  for (size_t j = 0; j < a.size(); ++j) {
    ASSERT_TRUE(samePoint(a, b, j)) << j;
    ASSERT_EQ(std::memcmp(&a.direct[j], &b.direct[j], sizeof(vec3)), 0) << j;
  }
  EXPECT_EQ(a.counters.valid, b.counters.valid);
  EXPECT_EQ(a.counters.rays, b.counters.rays);

  // Another iteration draws other jitter: the points move.
  const MeasurementPoints c = runPass(s, settings, 6, 2);
  size_t moved = 0;
  for (size_t j = 0; j < a.size(); ++j) moved += !samePoint(a, c, j);
  EXPECT_GT(moved, a.size() / 2);
}

// The pass sizes its arrays without initialising them (math/overwrite_allocator.h), so it must
// write every byte of every pixel's records itself: over storage full of garbage, the same
// records as a fresh pass.
TEST(CameraPass, WritesEveryRecordOverGarbage) {
  LoadedScene s("cornell-spheres.gltf");
  const CameraPassSettings settings = smallImage(40, 24);
  const MeasurementPoints fresh = runPass(s, settings, 3);
  tbb::task_arena arena(2);
  MeasurementPoints mp;
  traceCameraPass(s.scene, s.bvh, s.camera, settings, 0, arena, &mp);
  std::memset(static_cast<void*>(mp.keys.data()), 0xa5, mp.keys.size() * sizeof(HitKey));
  std::memset(static_cast<void*>(mp.points.data()), 0xa5,
              mp.points.size() * sizeof(MeasurementPoint));
  std::memset(static_cast<void*>(mp.footprints.data()), 0xa5,
              mp.footprints.size() * sizeof(PointFootprint));
  std::memset(static_cast<void*>(mp.direct.data()), 0xa5, mp.direct.size() * sizeof(vec3));
  traceCameraPass(s.scene, s.bvh, s.camera, settings, 3, arena, &mp);
  ASSERT_EQ(mp.size(), fresh.size());
  size_t valid = 0;
  for (size_t j = 0; j < mp.size(); ++j) {
    ASSERT_TRUE(samePoint(mp, fresh, j)) << j;
    ASSERT_EQ(std::memcmp(&mp.direct[j], &fresh.direct[j], sizeof(vec3)), 0) << j;
    valid += mp.valid(j);
  }
  EXPECT_GT(valid, mp.size() / 2);
}

// A watched first pass shows its direct light as it goes: the pixels it has not traced yet are
// black (the pass zeroes `direct` when it sizes the arrays, the rest of the records it leaves
// for the pass to write).
TEST(CameraPass, UntracedPixelsAreBlackWhileWatched) {
  LoadedScene s("cornell-box.gltf");
  tbb::task_arena arena(2);
  MeasurementPoints mp;
  // A larger image first, so the watched pass resizes storage that holds lit pixels.
  traceCameraPass(s.scene, s.bvh, s.camera, smallImage(64, 80), 0, arena, &mp);
  const CameraPassSettings settings = smallImage(64, 64);
  int calls = 0;
  size_t litBefore = 0, litLastRowsEarly = 0;
  traceCameraPass(s.scene, s.bvh, s.camera, settings, 0, arena, &mp, [&](double) {
    if (calls++ == 0) {
      // 16 tiles of 16² in 16 pieces: after the first piece only tile 0 (the top-left 16²) is
      // traced, so every other pixel must still be black.
      for (size_t j = 0; j < mp.size(); ++j) {
        const bool lit = mp.direct[j] != vec3(0.f);
        litBefore += lit;
        if (j / 64 >= 16 || j % 64 >= 16) litLastRowsEarly += lit;
      }
    }
    return true;
  });
  EXPECT_GT(calls, 0);
  EXPECT_GT(litBefore, 0u);
  EXPECT_EQ(litLastRowsEarly, 0u);
  size_t litAfter = 0;
  for (size_t j = 16 * 64; j < mp.size(); ++j) litAfter += mp.direct[j] != vec3(0.f);
  EXPECT_GT(litAfter, mp.size() / 4);  // the floor and walls, lit directly
}

// A stopped pass leaves the tiles it did not trace as invalid, unlit points, even where the
// storage held an earlier pass's records.
TEST(CameraPass, StoppedPassLeavesTheRestInvalid) {
  LoadedScene s("cornell-box.gltf");
  tbb::task_arena arena(2);
  MeasurementPoints mp;
  traceCameraPass(s.scene, s.bvh, s.camera, smallImage(64, 80), 0, arena, &mp);
  EXPECT_FALSE(traceCameraPass(s.scene, s.bvh, s.camera, smallImage(64, 64), 1, arena, &mp,
                               [](double) { return false; }));
  size_t validInTile0 = 0, validElsewhere = 0, litElsewhere = 0;
  for (size_t j = 0; j < mp.size(); ++j) {
    const bool tile0 = j / 64 < 16 && j % 64 < 16;
    (tile0 ? validInTile0 : validElsewhere) += mp.valid(j);
    if (!tile0) litElsewhere += mp.direct[j] != vec3(0.f) || mp.keys[j].radius != 0.f;
  }
  EXPECT_GT(validInTile0, 0u);
  EXPECT_EQ(validElsewhere, 0u);
  EXPECT_EQ(litElsewhere, 0u);
}

TEST(CameraPass, ReusesTheOutputAcrossIterations) {
  LoadedScene s("cornell-box.gltf");
  const CameraPassSettings settings = smallImage(16, 16);
  tbb::task_arena arena(2);
  MeasurementPoints mp;
  traceCameraPass(s.scene, s.bvh, s.camera, settings, 0, arena, &mp);
  const HitKey* keys = mp.keys.data();
  const MeasurementPoint* data = mp.points.data();
  const uint64_t firstValid = mp.counters.valid;
  traceCameraPass(s.scene, s.bvh, s.camera, settings, 1, arena, &mp);
  EXPECT_EQ(mp.keys.data(), keys);
  EXPECT_EQ(mp.points.data(), data);
  // Counters are per pass, not accumulated.
  const MeasurementPoints fresh = runPass(s, settings, 1);
  EXPECT_EQ(mp.counters.valid, fresh.counters.valid);
  EXPECT_LT(mp.counters.valid, firstValid + 30);
}

}  // namespace
}  // namespace quartet
