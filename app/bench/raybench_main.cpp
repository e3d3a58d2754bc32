// quartet-raybench: path-tracer rays per second per core against a raw Embree rtcIntersect1
// loop over the same scene, in one run. The raw loop traces the same kind of rays (camera rays,
// then cosine-distributed diffuse bounces) with nothing but Embree calls, so the ratio is the
// share of the path tracer's time that goes to shading, sampling and bookkeeping.
#include <CLI/CLI.hpp>
#include <embree3/rtcore.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "bench_clock.h"
#include "integrator/path_tracer.h"
#include "sampling/rng.h"
#include "sampling/warp.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"

namespace {

using namespace quartet;


struct Timing {
  double wall = 0, cpu = 0;
  uint64_t rays = 0;
};

// The raw loop: its own device and scene, built the way EmbreeBvh builds them.
Timing rawEmbreeLoop(const Scene& scene, const Camera& camera, int width, int height, int bounces, int passes) {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene rs = rtcNewScene(device);
  rtcSetSceneFlags(rs, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(rs, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        12, scene.positions.size() + 1));
  std::memcpy(v, scene.positions.data(), scene.positions.size() * 12);
  auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12,
                                                             scene.triangles.size()));
  std::memcpy(idx, scene.triangles.data(), scene.triangles.size() * 12);
  rtcCommitGeometry(g);
  rtcAttachGeometry(rs, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(rs);

  enableFlushToZero();
  Timing t;
  const double w0 = wallSeconds(), c0 = cpuSeconds();
  const float aspect = static_cast<float>(width) / height;
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        Rng rng(hashIndices(7, pass, y * width + x));
        const float jx = rng.uniform(), jy = rng.uniform();
        Ray r = camera.generateRay(vec2((x + jx) / width, (y + jy) / height), aspect);
        for (int b = 0; b <= bounces; ++b) {
          RTCIntersectContext ctx;
          rtcInitIntersectContext(&ctx);
          RTCRayHit rh;
          rh.ray.org_x = r.o.x, rh.ray.org_y = r.o.y, rh.ray.org_z = r.o.z;
          rh.ray.dir_x = r.d.x, rh.ray.dir_y = r.d.y, rh.ray.dir_z = r.d.z;
          rh.ray.tnear = 0.f, rh.ray.tfar = kInfinity, rh.ray.time = 0.f;
          rh.ray.mask = ~0u, rh.ray.id = 0, rh.ray.flags = 0;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rtcIntersect1(rs, &ctx, &rh);
          ++t.rays;
          if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
          vec3 n = glm::normalize(vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
          if (glm::dot(n, r.d) > 0.f) n = -n;
          vec3 p = r.o + r.d * rh.ray.tfar;
          r.o = p + n * 1e-4f;
          r.d = Frame::fromNormal(n).toWorld(sampleCosineHemisphere(vec2{rng.uniform(), rng.uniform()}));
        }
      }
  t.wall = wallSeconds() - w0;
  t.cpu = cpuSeconds() - c0;
  rtcReleaseScene(rs);
  rtcReleaseDevice(device);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenePath = "assets/scenes/cornell-box.gltf";
  int width = 256, height = 256, passes = 8, bounces = 4;
  CLI::App app{"quartet-raybench: path-tracer rays/s per core against a raw Embree rtcIntersect1 loop"};
  app.add_option("scene", scenePath, "glTF scene")->capture_default_str();
  app.add_option("--width", width)->capture_default_str();
  app.add_option("--height", height)->capture_default_str();
  app.add_option("--passes", passes, "samples per pixel for each side")->capture_default_str();
  app.add_option("--bounces", bounces, "diffuse bounces of the raw loop")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    Scene scene = loadGltfScene(scenePath);
    Camera camera = selectCamera(scene, "", nullptr);
    EmbreeBvh bvh(scene);
    // Both sides single-threaded: the figure is per core.
    PathTracerSettings ps;
    ps.width = width;
    ps.height = height;
    ps.threads = 1;
    ps.maxDepth = bounces + 1;
    PathTracer pt(scene, bvh, camera, ps);
    ps.genericKernel = true;
    PathTracer generic(scene, bvh, camera, ps);
    // Interleaved passes so that load from the other core hits both kernels alike.
    double ptCpu = 0, ptWall = 0, genericCpu = 0;
    for (int i = 0; i < passes; ++i) {
      double c0 = cpuSeconds(), w0 = wallSeconds();
      pt.renderPass();
      ptCpu += cpuSeconds() - c0;
      ptWall += wallSeconds() - w0;
      c0 = cpuSeconds();
      generic.renderPass();
      genericCpu += cpuSeconds() - c0;
    }
    const uint64_t ptRays = pt.stats().rays + pt.stats().shadowRays;
    const uint64_t genericRays = generic.stats().rays + generic.stats().shadowRays;
    const Timing raw = rawEmbreeLoop(scene, camera, width, height, bounces, passes);
    std::printf("scene %s, %dx%d, %d passes, 1 thread\n", scenePath.c_str(), width, height, passes);
    std::printf("raw rtcIntersect1 loop : %10llu rays  %.3f s cpu  %.3f s wall  %.2f Mrays/s per core\n",
                static_cast<unsigned long long>(raw.rays), raw.cpu, raw.wall, raw.rays / raw.cpu * 1e-6);
    std::printf("path tracer (NEE+MIS)  : %10llu rays  %.3f s cpu  %.3f s wall  %.2f Mrays/s per core "
                "(%llu closest-hit + %llu shadow)\n",
                static_cast<unsigned long long>(ptRays), ptCpu, ptWall, ptRays / ptCpu * 1e-6,
                static_cast<unsigned long long>(pt.stats().rays),
                static_cast<unsigned long long>(pt.stats().shadowRays));
    std::printf("path tracer / raw      : %.2f\n", (ptRays / ptCpu) / (raw.rays / raw.cpu));
    std::printf("effects: %s\n", scene.effects.describe().c_str());
    std::printf("kernel for this scene's effects : %.3f s cpu, %.2f Mrays/s\n", ptCpu, ptRays / ptCpu * 1e-6);
    std::printf("kernel for all effects          : %.3f s cpu, %.2f Mrays/s  (specialized/generic time %.3f)\n",
                genericCpu, genericRays / genericCpu * 1e-6, ptCpu / genericCpu);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quartet-raybench: %s\n", e.what());
    return 2;
  }
  return 0;
}
