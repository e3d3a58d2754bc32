#include "camera/measurement_points.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <stdexcept>

#include "camera/ray_differential.h"
#include "material/bsdf_world.h"
#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/light_sampler.h"
#include "scene/placed_triangle.h"

namespace quartet {
namespace {

constexpr int kTileSize = 16;
constexpr uint64_t kCameraPassStream = 0x4d50;  // "MP": apart from the path tracer's streams

Rng pixelStream(uint64_t seed, uint64_t iteration, size_t pixel) {
  return Rng(hashIndices(seed, kCameraPassStream, pixel, iteration));
}

vec2 jitteredFilmPosition(Rng& rng, int x, int y, int w, int h) {
  const float u = rng.uniform(), v = rng.uniform();
  return vec2((x + u) / w, (y + v) / h);
}

struct CameraTracer {
  const Scene& scene;
  const EmbreeBvh& bvh;
  const CameraPassSettings& s;

  // Direct light at x_j (k = 1 in method.md §1): one light sample and one BSDF sample,
  // weighted by the power heuristic, as the path tracer does. The photons exclude k = 1 in this
  // mode (minPhotonDepth), so the two techniques here are the only ones for those paths. Light
  // sampling alone is unbiased too, but its variance is infinite where an emitter meets x_j's
  // surface at an edge (cos·cos/d² grows without bound): with several samples per point per
  // iteration, such outliers made a furnace's error *grow* from 100 to 1000 iterations. The
  // BSDF sample carries those near-field directions with a bounded weight.
  vec3 directEstimate(const SurfaceHit& hit, const BsdfParams& bsdf, vec3 wo, Rng& rng,
                      CameraPassCounters& counters) const {
    vec3 L(0.f);
    const float uLight = rng.uniform();
    const vec2 uPos{rng.uniform(), rng.uniform()};  // braces: evaluated in order
    LightLiSample ls;
    if (sampleLightLi(scene, hit.p, uLight, uPos, &ls) && !isBlack(ls.Li)) {
      const vec3 f = bsdfEvalWorld(bsdf, hit, wo, ls.wi, TransportMode::Radiance);
      if (!isBlack(f)) {
        ++counters.shadowRays;
        if (!bvh.occluded(spawnRayTo(hit, ls.pLight))) {
          const float w =
              ls.delta ? 1.f : powerHeuristic(ls.pdf, bsdfPdfWorld(bsdf, hit, wo, ls.wi));
          L += f * ls.Li * (w / ls.pdf);
        }
      }
    }
    const float uLobe = rng.uniform();
    const vec2 uDir{rng.uniform(), rng.uniform()};
    BsdfWorldSample bs;
    if (bsdfSampleWorld(bsdf, hit, wo, uLobe, uDir, TransportMode::Radiance, &bs) &&
        !isBlack(bs.weight)) {
      ++counters.shadowRays;
      RayHit rh;
      const Ray ray = spawnRay(hit, bs.wi);
      if (!bvh.intersect(ray, &rh)) {
        if (scene.environment) {
          const float w =
              bs.isDelta() ? 1.f : powerHeuristic(bs.pdf, environmentLiPdf(scene, bs.wi));
          L += bs.weight * environmentLe(scene, bs.wi) * w;
        }
      } else if (lightOfTriangle(scene, rh.instance, rh.triangle) >= 0) {
        // Only an emitter's hit is interpolated: most of these rays end on unlit surfaces,
        // whose attributes the estimate never reads.
        const SurfaceHit lightHit = makeSurfaceHit(scene, ray, rh);
        const vec3 le = areaLightLe(scene, lightHit, -bs.wi);
        if (!isBlack(le)) {
          const float w =
              bs.isDelta() ? 1.f : powerHeuristic(bs.pdf, areaLightLiPdf(scene, lightHit, hit.p));
          L += bs.weight * le * w;
        }
      }
    }
    return L;
  }

  // Traces one camera sub-path; fills *mp and returns the direct/emitted radiance it carries.
  // Scattering events: emission seen after d delta bounces is d events, NEE at x_j is d_j + 1,
  // a photon of depth k at x_j is k + d_j (method.md §1), so a point with d_j + 1 > maxDepth
  // can receive nothing and is invalid.
  template <bool kAbsorption>
  vec3 trace(Ray ray, RayDifferential rd, Rng& rng, HitKey* key, MeasurementPoint* mp,
             PointFootprint* footprint, CameraPassCounters& counters) const {
    *key = HitKey{};
    *mp = MeasurementPoint{};
    if (footprint) *footprint = PointFootprint{};
    vec3 L(0.f), beta(1.f);
    const Material* medium = nullptr;  // the absorbing dielectric the path is inside
    for (int depth = 0;; ++depth) {
      RayHit rh;
      ++counters.rays;
      if (!bvh.intersect(ray, &rh)) {
        ++counters.escaped;
        // Seen directly or through delta bounces: no other technique finds these paths.
        if (scene.environment) L += beta * environmentLe(scene, ray.d);
        break;
      }
      const SurfaceHit hit = makeSurfaceHit(scene, ray, rh);
      if constexpr (kAbsorption) {
        if (medium) beta *= glm::exp(-medium->sigmaA() * rh.t);  // Beer–Lambert
      }
      transferDifferential(&rd, ray.d, rh.t, hit.ng);
      const vec3 wo = -ray.d;
      if (hit.light >= 0) L += beta * areaLightLe(scene, hit, wo);
      const Material& material = scene.materials[hit.material];
      const BsdfParams bsdf =
          resolveBsdf(material, scene.textures, hit.uv0, hit.uv1, hit.vertexColor);

      if (!bsdfIsDeltaOnly(bsdf)) {
        if (depth + 1 > s.maxDepth) {
          ++counters.deltaExhausted;
          break;
        }
        if (!isFinite(beta)) {
          ++counters.droppedNonFinite;
          break;
        }
        if (isBlack(beta)) {
          ++counters.zeroThroughput;
          break;
        }
        key->p = hit.p;
        key->facingNormal = hit.frontFace ? hit.ng : -hit.ng;
        key->deltaDepth = static_cast<uint16_t>(depth) & 0x1fff;
        key->transmits = (bsdfLobes(bsdf) & kLobeTransmission) != 0;
        key->frontFace = hit.frontFace;
        key->valid = true;
        mp->ns = hit.shading.n;
        mp->wo = wo;
        mp->weight = beta;
        mp->baseColor = bsdf.baseColor;
        mp->alpha = bsdf.alpha;
        mp->metallic = metallicUnorm(bsdf.metallic);
        mp->material = static_cast<uint16_t>(hit.material);
        mp->curvature = triangleCurvature(scene, hit.instance, hit.triangle);
        if (footprint) *footprint = {footprintRadius(rd), hit.errorMagnitude};
        ++counters.valid;
        if (s.directLight == DirectLight::NextEvent) {
          vec3 direct(0.f);
          const int n = std::max(1, s.directSamples);
          for (int i = 0; i < n; ++i) direct += directEstimate(hit, bsdf, wo, rng, counters);
          L += beta * direct / float(n);
        }
        break;
      }

      // A delta vertex: continue along the sampled delta lobe.
      if (depth + 1 > s.maxDepth) {
        ++counters.deltaExhausted;
        break;
      }
      const float uLobe = rng.uniform();
      const vec2 uDir{rng.uniform(), rng.uniform()};  // braces: evaluated in order
      BsdfWorldSample bs;
      if (!bsdfSampleWorld(bsdf, hit, wo, uLobe, uDir, TransportMode::Radiance, &bs) ||
          isBlack(bs.weight)) {
        ++counters.zeroThroughput;
        break;
      }
      beta *= bs.weight;
      vec3 dndx, dndy;
      shadingNormalDifferential(scene, hit, rd, &dndx, &dndy);
      if (bs.lobe & kLobeTransmission)
        refractDifferential(&rd, ray.d, bs.wi, hit.shading.n, dndx, dndy, 1.f / bs.etaRel);
      else
        reflectDifferential(&rd, ray.d, hit.shading.n, dndx, dndy);
      if constexpr (kAbsorption) {
        if (bs.lobe & kLobeTransmission)
          medium = hit.frontFace && material.absorbs() ? &material : nullptr;
      }
      ray = spawnRay(hit, bs.wi);
    }
    return L;
  }
};

}  // namespace

void setKeyRadii(MeasurementPoints* points, std::span<const float> radius, tbb::task_arena& arena) {
  if (radius.size() != points->size())
    throw std::invalid_argument("setKeyRadii: one radius per point");
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, radius.size(), 4096),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t j = r.begin(); j != r.end(); ++j)
                          points->keys[j].setRadius(radius[j], points->points[j].curvature);
                      });
  });
}

vec2 cameraPassFilmPosition(uint64_t seed, uint64_t iteration, int x, int y, int width,
                            int height) {
  Rng rng = pixelStream(seed, iteration, static_cast<size_t>(y) * width + x);
  return jitteredFilmPosition(rng, x, y, width, height);
}

namespace {

// Sizes *out for a w × h pass without initialising the records (OverwriteVector), the old ones
// not copied: the pass writes every pixel's records, so their pages are first touched by its
// workers. The direct radiance is zeroed, in parallel: a watched pass shows the pixels it has not
// traced yet black.
void sizePoints(MeasurementPoints* out, int w, int h, bool footprints, tbb::task_arena& arena) {
  const size_t n = static_cast<size_t>(w) * h;
  if (out->width != w || out->height != h || out->keys.size() != n) {
    out->width = w;
    out->height = h;
    out->keys.clear();
    out->keys.resize(n);
    out->points.clear();
    out->points.resize(n);
    out->direct.clear();
    out->direct.resize(n);
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, n, 16384), [&](const tbb::blocked_range<size_t>& r) {
            std::fill(out->direct.begin() + r.begin(), out->direct.begin() + r.end(), vec3(0.f));
          });
    });
  }
  if (footprints) {
    out->footprints.clear();
    out->footprints.resize(n);
  } else {
    out->releaseFootprints();
  }
}

// Calls f(x, y, pixel) for the pixels of tile `tile` (kTileSize² tiles, row-major).
template <class F>
void forEachTilePixel(int tile, int tilesX, int w, int h, F&& f) {
  const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
  for (int y = y0; y < glm::min(y0 + kTileSize, h); ++y)
    for (int x = x0; x < glm::min(x0 + kTileSize, w); ++x) f(x, y, static_cast<size_t>(y) * w + x);
}

struct AtomicCameraPassCounters {
  std::atomic<uint64_t> valid{0}, escaped{0}, deltaExhausted{0}, zeroThroughput{0}, dropped{0},
      rays{0}, shadowRays{0};
  void add(const CameraPassCounters& c) {
    valid += c.valid;
    escaped += c.escaped;
    deltaExhausted += c.deltaExhausted;
    zeroThroughput += c.zeroThroughput;
    dropped += c.droppedNonFinite;
    rays += c.rays;
    shadowRays += c.shadowRays;
  }
  CameraPassCounters load() const {
    return {valid, escaped, deltaExhausted, zeroThroughput, dropped, rays, shadowRays};
  }
};

}  // namespace

bool traceCameraPass(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                     const CameraPassSettings& settings, uint64_t iteration, tbb::task_arena& arena,
                     MeasurementPoints* out, const CameraPassBetween& between) {
  // Checked before *out changes: a refused pass leaves it as it was.
  if (settings.maxDepth > kMaxDepthLimit)  // HitKey::deltaDepth holds d_j ≤ kMaxDepthLimit
    throw std::invalid_argument("traceCameraPass: maxDepth above kMaxDepthLimit");
  if (scene.materials.size() > kMaxMaterials)
    throw std::length_error("traceCameraPass: more materials than a measurement point can name");
  const int w = settings.width, h = settings.height;
  sizePoints(out, w, h, settings.footprints, arena);
  out->materials.resize(scene.materials.size());
  for (size_t i = 0; i < scene.materials.size(); ++i)
    out->materials[i] = resolveBsdf(scene.materials[i], {}, vec2(0.f), vec2(0.f));
  const int tilesX = (w + kTileSize - 1) / kTileSize, tilesY = (h + kTileSize - 1) / kTileSize;
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  const bool absorption = scene.effects.has(Effect::Absorption);
  const CameraTracer tracer{scene, bvh, settings};

  auto tracePixel = [&](int x, int y, size_t pixel, CameraPassCounters& c) {
    Rng rng = pixelStream(settings.seed, iteration, pixel);
    const vec2 film = jitteredFilmPosition(rng, x, y, w, h);
    const Ray ray = camera.generateRay(film, aspect);
    const RayDifferential rd =
        cameraRayDifferential(camera, cameraRayDirection(camera, film, aspect), w, h);
    HitKey* key = &out->keys[pixel];
    MeasurementPoint* mp = &out->points[pixel];
    PointFootprint* fp = settings.footprints ? &out->footprints[pixel] : nullptr;
    vec3 L = absorption ? tracer.trace<true>(ray, rd, rng, key, mp, fp, c)
                        : tracer.trace<false>(ray, rd, rng, key, mp, fp, c);
    if (!isFinite(L) || L.x < 0.f || L.y < 0.f || L.z < 0.f) {
      ++c.droppedNonFinite;  // never let a NaN reach the film; counted and reported
      L = vec3(0.f);
    }
    out->direct[pixel] = L;
  };

  AtomicCameraPassCounters counters;
  const int tiles = tilesX * tilesY;
  const int pieces = between ? std::min(tiles, kCameraPassPieces) : 1;
  bool stopped = false;
  int tracedTiles = 0;
  for (int piece = 0; piece < pieces && !stopped; ++piece) {
    const int firstTile = tiles * piece / pieces, endTile = tiles * (piece + 1) / pieces;
    tracedTiles = endTile;
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<int>(firstTile, endTile), [&](const tbb::blocked_range<int>& r) {
            enableFlushToZero();
            CameraPassCounters c;
            for (int tile = r.begin(); tile != r.end(); ++tile)
              forEachTilePixel(tile, tilesX, w, h,
                               [&](int x, int y, size_t pixel) { tracePixel(x, y, pixel, c); });
            counters.add(c);
          });
    });
    if (piece + 1 < pieces) stopped = !between(double(endTile) / double(tiles));
  }
  if (stopped) {
    // The records of the tiles not traced are storage the pass never wrote (OverwriteVector):
    // made invalid points without light, so a stopped pass leaves a consistent, if partial, set.
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(tracedTiles, tiles),
                        [&](const tbb::blocked_range<int>& r) {
                          for (int tile = r.begin(); tile != r.end(); ++tile)
                            forEachTilePixel(tile, tilesX, w, h, [&](int, int, size_t pixel) {
                              out->keys[pixel] = HitKey{};
                              out->points[pixel] = MeasurementPoint{};
                              out->direct[pixel] = vec3(0.f);
                              if (settings.footprints) out->footprints[pixel] = PointFootprint{};
                            });
                        });
    });
  }
  out->counters = counters.load();
  return !stopped;
}

}  // namespace quartet
