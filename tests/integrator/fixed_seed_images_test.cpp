// Fixed-seed images, bit for bit: every photon method of kPhotonMethods and the path tracer, at
// a fixed seed, size, iteration count and thread count, hashed (FNV-1a over the raw bits of the
// film's per-pixel state) and compared with hashes recorded from the code. A refactoring must
// leave every hash as it is.
//
// When a hash changes on purpose (an estimator change, a new random stream, another order of a
// sum), say why in the commit that makes it and measure what it does to the images (relMSE
// against a reference at equal time, as docs/convergence.md does), then record the new hash the
// failure prints. A hash that changes without such a reason is a bug.
//
// The hashes hold for one build on one CPU path: Embree picks its kernels at run time by the
// CPU's ISA (SSE2, SSE4.2, AVX, AVX2, AVX-512), whose intersections differ in the last bits, so
// a CPU on another path (or another Embree or compiler) gets other hashes. Recorded with Embree
// 3.13.5's AVX-512 kernels and g++ 12, Release.
//
// Scenes: cornell-spheres and door-ajar. The first has a glass and a mirror sphere (specular
// camera paths, caustics through the radius probe and the grid), the second a light the camera
// cannot see (few visible paths: the seeding, the visibility chain and the replica exchanges do
// real work, and the D_uni clusters see a skewed density). Three iterations: the first probes
// the radii and seeds the chains, the second and third re-evaluate stored states against new
// points and use the density of the one before.
//
// Threads are pinned to 2: the MCMC methods run one replica set per thread, and sppm's chunks
// are sized per thread, which changes the order of its float sums, so photon images differ
// between 1 and 2 threads (all 17 hashes did). The path tracer's do not, and are checked at
// both. Repeated runs, in one process and in separate ones, gave the same hashes, and an
// iteration run in pieces under a watcher gives the unwatched image, so both are checked.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "integrator/path_tracer.h"
#include "integrator/photon_integrator.h"
#include "integrator/photon_methods.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace quartet {
namespace {

constexpr int kWidth = 48, kHeight = 36, kIterations = 3, kThreads = 2;
constexpr uint64_t kSeed = 7;

struct LoadedScene {
  Scene scene;
  std::unique_ptr<EmbreeBvh> bvh;
  Camera camera;
  explicit LoadedScene(const std::string& name)
      : scene(loadGltfScene(std::string(QUARTET_ASSETS_DIR) + "/scenes/" + name + ".gltf")),
        bvh(std::make_unique<EmbreeBvh>(scene)),
        camera(selectCamera(scene, "", nullptr)) {}
};

const LoadedScene& loaded(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LoadedScene>> scenes;
  auto& s = scenes[name];
  if (!s) s = std::make_unique<LoadedScene>(name);
  return *s;
}

struct Fnv1a {
  uint64_t h = 0xcbf29ce484222325ull;
  template <typename T>
  void add(const T* data, size_t count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    for (size_t i = 0; i < count * sizeof(T); ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  }
};

// r, N, τ and the direct sum of every pixel (all radiance() derives from), and each chain's image.
uint64_t photonHash(const PhotonIntegrator& integrator) {
  Fnv1a f;
  for (const SppmPixel& p : integrator.film().pixels()) {
    f.add(&p.n, 1);
    f.add(&p.radius, 1);
    f.add(&p.tau[0], 3);
    f.add(&p.directSum[0], 3);
  }
  const std::vector<float> image = integrator.radiance();
  f.add(image.data(), image.size());
  for (int c = 0; c < kChainCount; ++c) {
    const std::vector<float> chain = integrator.chainRadiance(c);
    f.add(chain.data(), chain.size());
  }
  return f.h;
}

// Shipped: the defaults (radius probe, automatic direct samples, chain images on, world-space
// clusters, lazy splats). Edited: the other side of each of those branches of an iteration.
enum class Settings { Shipped, Edited };

PhotonSettings settingsOf(Settings which, int threads) {
  PhotonSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.seed = kSeed;
  s.threads = threads;
  s.photonsPerIteration = 40000;
  s.seedCandidates = 10000;
  if (which == Settings::Edited) {
    s.radiusScale = 1.5f;
    s.directSamples = 2;
    s.chainImages = false;
    s.clusterSpace = ClusterSpace::Image;
    s.mis = MisHeuristic::Power;
    s.lazySplat = false;
    s.exchangeInterval = 2;
  }
  return s;
}

// watched: every iteration under an IterationControl whose progress period is ~0, so the
// camera pass, the probe, the seeding and the light pass all run in pieces with a preview after
// each; the image must not notice.
uint64_t renderPhotons(const std::string& scene, const std::string& method, Settings which,
                       int threads, bool watched) {
  const LoadedScene& ls = loaded(scene);
  PhotonIntegrator integrator(ls.scene, *ls.bvh, ls.camera, method, settingsOf(which, threads));
  std::atomic<bool> cancel{false};
  IterationControl control;
  control.cancel = &cancel;
  control.progressPeriod = 1e-9;
  int previews = 0;
  control.onProgress = [&](const IterationProgress&) { ++previews; };
  for (int i = 0; i < kIterations; ++i)
    EXPECT_TRUE(integrator.runIteration(watched ? &control : nullptr));
  if (watched) {
    EXPECT_GT(previews, kIterations);
  }
  return photonHash(integrator);
}

uint64_t renderPathTracer(const std::string& scene, int threads) {
  const LoadedScene& ls = loaded(scene);
  PathTracerSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.seed = kSeed;
  s.threads = threads;
  PathTracer pt(ls.scene, *ls.bvh, ls.camera, s);
  for (int i = 0; i < kIterations; ++i) pt.renderPass();
  const std::vector<float> image = pt.film().meanRgb();
  Fnv1a f;
  f.add(image.data(), image.size());
  return f.h;
}

struct Recorded {
  const char* scene;
  const char* method;  // a kPhotonMethods name, or "pt"
  Settings settings;
  uint64_t hash;
};

const Recorded kRecorded[] = {
    {"cornell-spheres", "pt", Settings::Shipped, 0x43e9f0166dd9ad5dull},
    {"cornell-spheres", "sppm", Settings::Shipped, 0x1c26113b1f5e2dfbull},
    {"cornell-spheres", "rapt", Settings::Shipped, 0xff1b1e66cd1548e4ull},
    {"cornell-spheres", "fourchain", Settings::Shipped, 0xfe7bb247fc8696d3ull},
    {"cornell-spheres", "l0l3", Settings::Shipped, 0x7af72ea05cb0ca8cull},
    {"cornell-spheres", "l0l1l3", Settings::Shipped, 0x7164038f97efdf48ull},
    {"cornell-spheres", "fourchain-nomis", Settings::Shipped, 0x81d376c5cf6df703ull},
    {"door-ajar", "pt", Settings::Shipped, 0x09262cf02887e1d0ull},
    {"door-ajar", "sppm", Settings::Shipped, 0xa20e82eb5d239896ull},
    {"door-ajar", "rapt", Settings::Shipped, 0xd7f6318e35b423c5ull},
    {"door-ajar", "fourchain", Settings::Shipped, 0xcaf23914eb615eb0ull},
    {"door-ajar", "l0l3", Settings::Shipped, 0x1fd4d279968126d0ull},
    {"door-ajar", "l0l1l3", Settings::Shipped, 0x0c16777d2a687be3ull},
    {"door-ajar", "fourchain-nomis", Settings::Shipped, 0x4ec49722889e9815ull},
    {"cornell-spheres", "sppm", Settings::Edited, 0x83bca53ba324ee71ull},
    {"cornell-spheres", "fourchain", Settings::Edited, 0x7f026a0cd165173eull},
    {"door-ajar", "fourchain", Settings::Edited, 0xdabdef2f1a35e9e7ull},
};

std::string hex(uint64_t h) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(h));
  return text;
}

void PrintTo(const Recorded& r, std::ostream* os) {
  *os << r.scene << " " << r.method << (r.settings == Settings::Edited ? " edited" : "");
}

class FixedSeedImages : public ::testing::TestWithParam<Recorded> {};

TEST_P(FixedSeedImages, MatchTheRecordedHash) {
  const Recorded& r = GetParam();
  if (std::string(r.method) == "pt") {
    for (int threads : {1, 2}) {
      const uint64_t h = renderPathTracer(r.scene, threads);
      EXPECT_EQ(hex(h), hex(r.hash)) << threads << " threads";
    }
    return;
  }
  EXPECT_EQ(hex(renderPhotons(r.scene, r.method, r.settings, kThreads, false)), hex(r.hash))
      << "unwatched";
  EXPECT_EQ(hex(renderPhotons(r.scene, r.method, r.settings, kThreads, true)), hex(r.hash))
      << "watched";
}

INSTANTIATE_TEST_SUITE_P(Recorded, FixedSeedImages, ::testing::ValuesIn(kRecorded),
                         [](const auto& info) {
                           std::string name =
                               std::string(info.param.scene) + "_" + info.param.method;
                           if (info.param.settings == Settings::Edited) name += "_edited";
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// A method added to the table must get its hashes here too.
TEST(FixedSeedImages, EveryMethodHasAHashOnBothScenes) {
  for (const char* scene : {"cornell-spheres", "door-ajar"})
    for (const PhotonMethod& m : kPhotonMethods) {
      int found = 0;
      for (const Recorded& r : kRecorded)
        found +=
            r.settings == Settings::Shipped && r.scene == std::string(scene) && r.method == m.name;
      EXPECT_EQ(found, 1) << scene << " " << m.name;
    }
}

}  // namespace
}  // namespace quartet
