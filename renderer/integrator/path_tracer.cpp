#include "integrator/path_tracer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "material/bsdf.h"
#include "material/bsdf_world.h"
#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/light_sampler.h"

namespace quartet {
namespace {

constexpr int kTileSize = 16;
constexpr uint64_t kPathTracerStream = 0x5054;  // "PT": keeps PT streams apart from others

struct TileCounters {
  uint64_t rays = 0, shadowRays = 0, dropped = 0;
};

struct Tracer {
  const Scene& scene;
  const EmbreeBvh& bvh;
  const PathTracerSettings& s;

  // Radiance along one camera ray. kAbsorption compiles Beer–Lambert tracking in only for
  // scenes whose Effects hold Absorption (architecture.md "Transport code pays only for what
  // the set holds").
  template <bool kAbsorption>
  vec3 radiance(Ray ray, Rng& rng, TileCounters& counters) const {
    vec3 L(0.f), beta(1.f);
    bool lastDelta = true;  // camera rays and delta bounces see emitters without MIS
    float lastPdf = 0.f;
    vec3 lastP = ray.o;
    const Material* medium = nullptr;
    float etaScale = 1.f;  // product of η_rel² crossed: undoes radiance compression for RR
    for (int depth = 0;; ++depth) {
      RayHit rh;
      ++counters.rays;
      if (!bvh.intersect(ray, &rh)) {
        // The environment, weighted against its own light samples as an area light is.
        if (scene.environment) {
          const vec3 le = environmentLe(scene, ray.d);
          const float w = lastDelta ? 1.f : powerHeuristic(lastPdf, environmentLiPdf(scene, ray.d));
          L += beta * le * w;
        }
        break;
      }
      const SurfaceHit hit = makeSurfaceHit(scene, ray, rh);
      if constexpr (kAbsorption) {
        if (medium) beta *= glm::exp(-medium->sigmaA() * rh.t);
      }
      const vec3 wo = -ray.d;
      if (hit.light >= 0) {
        vec3 le = areaLightLe(scene, hit, wo);
        if (!isBlack(le)) {
          float w = 1.f;
          if (!lastDelta) {
            float lightPdf = areaLightLiPdf(scene, hit, lastP);
            w = powerHeuristic(lastPdf, lightPdf);
          }
          L += beta * le * w;
        }
      }
      if (depth >= s.maxDepth) break;

      const Material& material = scene.materials[hit.material];
      const BsdfParams bsdf =
          resolveBsdf(material, scene.textures, hit.uv0, hit.uv1, hit.vertexColor);
      const bool deltaOnly = bsdfIsDeltaOnly(bsdf);

      // Next-event estimation, weighted against BSDF sampling by the power heuristic.
      const float uLight = rng.uniform();
      const vec2 uLightPos{rng.uniform(), rng.uniform()};  // braces: evaluated in order
      if (!deltaOnly) {
        LightLiSample ls;
        if (sampleLightLi(scene, hit.p, uLight, uLightPos, &ls) && !isBlack(ls.Li)) {
          vec3 f = bsdfEvalWorld(bsdf, hit, wo, ls.wi, TransportMode::Radiance);
          if (!isBlack(f)) {
            ++counters.shadowRays;
            if (!bvh.occluded(spawnRayTo(hit, ls.pLight))) {
              float w = 1.f;
              if (!ls.delta) w = powerHeuristic(ls.pdf, bsdfPdfWorld(bsdf, hit, wo, ls.wi));
              L += beta * f * ls.Li * (w / ls.pdf);
            }
          }
        }
      }

      // Continue the path by sampling the BSDF.
      const float uLobe = rng.uniform();
      const vec2 uDir{rng.uniform(), rng.uniform()};  // braces: evaluated in order
      BsdfWorldSample bs;
      if (!bsdfSampleWorld(bsdf, hit, wo, uLobe, uDir, TransportMode::Radiance, &bs)) break;
      beta *= bs.weight;
      lastDelta = bs.isDelta();
      lastPdf = bs.pdf;
      lastP = hit.p;
      etaScale *= bs.etaRel * bs.etaRel;
      if constexpr (kAbsorption) {
        if (bs.lobe & kLobeTransmission)
          medium = hit.frontFace && material.absorbs() ? &material : nullptr;
      }

      // Russian roulette on the throughput with the 1/η² radiance scaling undone, so paths
      // inside glass are not killed for carrying compressed radiance.
      const float uRoulette = rng.uniform();
      if (depth + 1 >= s.rouletteDepth) {
        float q = glm::min(maxComponent(beta) * etaScale, 0.95f);
        if (!(q > 0.f) || uRoulette >= q) break;
        beta /= q;
      }
      ray = spawnRay(hit, bs.wi);
    }
    return L;
  }
};

}  // namespace

struct PathTracer::Impl {
  tbb::task_arena arena;
  explicit Impl(int threads) : arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
};

PathTracer::PathTracer(const Scene& scene, const EmbreeBvh& bvh, const Camera& camera,
                       const PathTracerSettings& settings)
    : scene_(scene),
      bvh_(bvh),
      camera_(camera),
      settings_(settings),
      film_(settings.width, settings.height),
      impl_(std::make_unique<Impl>(settings.threads)) {}

PathTracer::~PathTracer() = default;

void PathTracer::renderPass() {
  const auto start = std::chrono::steady_clock::now();
  const int w = settings_.width, h = settings_.height;
  const int tilesX = (w + kTileSize - 1) / kTileSize, tilesY = (h + kTileSize - 1) / kTileSize;
  const uint64_t pass = film_.samplesPerPixel();
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  const bool absorption = settings_.genericKernel || scene_.effects.has(Effect::Absorption);
  std::atomic<uint64_t> rays{0}, shadowRays{0}, dropped{0};
  Tracer tracer{scene_, bvh_, settings_};

  impl_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& r) {
          enableFlushToZero();
          TileCounters counters;
          for (int tile = r.begin(); tile != r.end(); ++tile) {
            const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
            for (int y = y0; y < glm::min(y0 + kTileSize, h); ++y)
              for (int x = x0; x < glm::min(x0 + kTileSize, w); ++x) {
                const size_t pixel = static_cast<size_t>(y) * w + x;
                Rng rng(hashIndices(settings_.seed, kPathTracerStream, pixel, pass));
                const float jx = rng.uniform(),
                            jy = rng.uniform();  // sequenced: argument order is unspecified
                const vec2 film((x + jx) / w, (y + jy) / h);
                const Ray ray = camera_.generateRay(film, aspect);
                vec3 L = absorption ? tracer.radiance<true>(ray, rng, counters)
                                    : tracer.radiance<false>(ray, rng, counters);
                if (!isFinite(L) || L.x < 0.f || L.y < 0.f || L.z < 0.f) {
                  ++counters.dropped;  // never let a NaN reach the film; counted and reported
                  continue;
                }
                film_.add(pixel, L);
              }
          }
          rays += counters.rays;
          shadowRays += counters.shadowRays;
          dropped += counters.dropped;
        });
  });
  film_.addSamplesPerPixel(1);
  stats_.samples += static_cast<uint64_t>(w) * h;
  stats_.rays += rays;
  stats_.shadowRays += shadowRays;
  stats_.droppedNonFinite += dropped;
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

ProgressiveStats PathTracer::progressiveStats() const {
  ProgressiveStats s;
  s.iterations = film_.samplesPerPixel();
  s.paths = stats_.samples;
  s.droppedNonFinite = stats_.droppedNonFinite;
  s.pathTracer = &stats_;
  return s;
}

std::vector<float> PathTracer::sampleCounts() const {
  return std::vector<float>(static_cast<size_t>(settings_.width) * settings_.height,
                            static_cast<float>(film_.samplesPerPixel()));
}

nlohmann::json toJson(const PathTracerStats& s, uint64_t samplesPerPixel) {
  return {{"samplesPerPixel", samplesPerPixel},
          {"samples", s.samples},
          {"rays", s.rays},
          {"shadowRays", s.shadowRays},
          {"raysPerSecond", static_cast<double>(s.rays + s.shadowRays) / std::max(s.seconds, 1e-9)},
          {"droppedNonFinite", s.droppedNonFinite}};
}

}  // namespace quartet
