#include "scene/embree_bvh.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "scene/normal_map.h"
#include "scene/placed_triangle.h"

namespace quartet {
namespace {

void throwOnDeviceError(RTCDevice device, const char* what) {
  // Embree errors are bugs or resource exhaustion, never user input; the C API cannot throw, so
  // the error is polled after each step that can fail.
  RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(code)) + ")");
}

bool validRay(const Ray& r) {
  return isFinite(r.o) && isFinite(r.d) && r.tmin >= 0.f && !(r.tmax < r.tmin) &&
         !std::isnan(r.tmax) && (r.d.x != 0.f || r.d.y != 0.f || r.d.z != 0.f);
}

RTCRay toRtcRay(const Ray& r) {
  RTCRay q;
  q.org_x = r.o.x;
  q.org_y = r.o.y;
  q.org_z = r.o.z;
  q.tnear = r.tmin;
  q.dir_x = r.d.x;
  q.dir_y = r.d.y;
  q.dir_z = r.d.z;
  q.time = 0.f;
  q.tfar = r.tmax;
  q.mask = 0xffffffffu;
  q.id = 0;
  q.flags = 0;
  return q;
}

// alphaMode MASK (material.h): hits where the base colour's alpha is below the cutoff are not
// hits. One filter for closest-hit and shadow queries, so cut-outs are consistent everywhere;
// the alpha depends on uvs only, so an instance's transform does not enter.
void alphaMaskFilter(const RTCFilterFunctionNArguments* args) {
  const auto& data = *static_cast<const EmbreeBvh::GeometryData*>(args->geometryUserPtr);
  const Scene& scene = *data.scene;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const uint32_t t = data.firstTriangle + RTCHitN_primID(args->hit, args->N, i);
    const Material& m = scene.materials[scene.triMaterial[t]];
    if (!m.alphaMask) continue;
    const float b1 = RTCHitN_u(args->hit, args->N, i), b2 = RTCHitN_v(args->hit, args->N, i);
    if (maskedAlpha(scene, m, scene.triangles[t], b1, b2) < m.alphaCutoff) args->valid[i] = 0;
  }
}

// One scene's build as a share [base, base + span) of the load's fraction.
struct BuildShare {
  const LoadProgress* progress;
  double base, span;
};

bool reportBuild(void* ptr, double n) {
  const auto& share = *static_cast<const BuildShare*>(ptr);
  if (share.progress->report) share.progress->report("BVH", share.base + share.span * n);
  return !share.progress->cancelled();  // false stops Embree's build: RTC_ERROR_CANCELLED
}

// Commits `scene`, reporting its build as `share` of the load when watched.
void commitWatched(RTCDevice device, RTCScene scene, const LoadProgress* progress, double base,
                   double span) {
  BuildShare share{progress, base, span};
  if (progress) rtcSetSceneProgressMonitorFunction(scene, reportBuild, &share);
  rtcCommitScene(scene);
  if (progress) {
    rtcSetSceneProgressMonitorFunction(scene, nullptr, nullptr);
    if (progress->cancelled()) throw LoadCancelled();
  }
  throwOnDeviceError(device, "building the BVH");
}

RTCScene newScene(RTCDevice device) {
  RTCScene scene = rtcNewScene(device);
  // Robust mode: watertight traversal, so rays through shared edges and corners do not slip
  // between triangles (light leaks at room corners).
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  return scene;
}

}  // namespace

float maskedAlpha(const Scene& scene, const Material& m, uvec3 tri, float b1, float b2) {
  float a = m.baseAlpha;
  if (m.baseColorTexture.present()) {
    const float b0 = 1.f - b1 - b2;
    const vec2 uv0 = b0 * scene.uv0[tri.x] + b1 * scene.uv0[tri.y] + b2 * scene.uv0[tri.z];
    const vec2 uv1 = b0 * scene.uv1[tri.x] + b1 * scene.uv1[tri.y] + b2 * scene.uv1[tri.z];
    a *= scene.textures[m.baseColorTexture.texture].alphaLookup(m.baseColorTexture.uv(uv0, uv1));
  }
  return a;
}

void enableFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

void EmbreeBvh::attachTriangles(RTCScene target, const Scene& scene, uint32_t firstTriangle,
                                uint32_t count, uint32_t firstVertex, uint32_t vertexCount,
                                GeometryData* data) {
  RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree reads vertex buffers with 16-byte loads: one float of padding after the last vertex.
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount + 1));
  std::memcpy(v, scene.positions.data() + firstVertex, vertexCount * sizeof(vec3));
  auto* idx = static_cast<uvec3*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), count));
  const uvec3* tris = scene.triangles.data() + firstTriangle;
  if (firstVertex == 0)
    std::memcpy(idx, tris, count * sizeof(uvec3));
  else
    for (uint32_t i = 0; i < count; ++i) idx[i] = tris[i] - uvec3(firstVertex);
  // Only a scene with cut-outs pays for a filter call per candidate hit.
  if (scene.effects.has(Effect::AlphaMask)) {
    *data = GeometryData{&scene, firstTriangle};
    rtcSetGeometryUserData(geom, data);
    rtcSetGeometryIntersectFilterFunction(geom, alphaMaskFilter);
    rtcSetGeometryOccludedFilterFunction(geom, alphaMaskFilter);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(target, geom, 0);
  rtcReleaseGeometry(geom);
}

EmbreeBvh::EmbreeBvh(const Scene& scene, const LoadProgress* progress) {
  const auto start = std::chrono::steady_clock::now();
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  try {
    build(scene, progress);
  } catch (...) {
    release();  // a cancelled or failed build: no destructor will run
    throw;
  }
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void EmbreeBvh::build(const Scene& scene, const LoadProgress* progress) {
  scene_ = newScene(device_);
  geometryData_.resize(1 + scene.meshes.size());
  // The builds' shares of the BVH phase: by triangles, an instance counting as one.
  const double total = double(scene.triangles.size() + scene.instances.size()) + 1.0;
  double built = 0.0;
  if (scene.worldTriangleCount() > 0)
    attachTriangles(scene_, scene, 0, scene.worldTriangleCount(), 0, scene.worldVertexCount(),
                    &geometryData_[0]);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshPrototype& mesh = scene.meshes[m];
    RTCScene child = newScene(device_);
    attachTriangles(child, scene, mesh.firstTriangle, mesh.triangleCount, mesh.firstVertex,
                    mesh.vertexCount, &geometryData_[1 + m]);
    meshScenes_.push_back(child);
    commitWatched(device_, child, progress, kLoadBvhStart + (1.0 - kLoadBvhStart) * built / total,
                  (1.0 - kLoadBvhStart) * mesh.triangleCount / total);
    built += mesh.triangleCount;
  }
  // Instance i is geometry i + 1 of the top-level scene (0 is the baked triangles), so a hit's
  // instID names it without a lookup.
  meshFirstTriangle_.resize(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& in = scene.instances[i];
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(geom, meshScenes_[in.mesh]);
    float xfm[12];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) xfm[3 * c + r] = in.linear[c][r];
    for (int r = 0; r < 3; ++r) xfm[9 + r] = in.translation[r];
    rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom, static_cast<unsigned>(i + 1));
    rtcReleaseGeometry(geom);
    meshFirstTriangle_[i] = scene.meshes[in.mesh].firstTriangle;
  }
  commitWatched(device_, scene_, progress, kLoadBvhStart + (1.0 - kLoadBvhStart) * built / total,
                (1.0 - kLoadBvhStart) * (total - built) / total);
}

EmbreeBvh::~EmbreeBvh() {
  release();
}

void EmbreeBvh::release() {
  for (RTCScene s : meshScenes_) rtcReleaseScene(s);
  meshScenes_.clear();
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

bool EmbreeBvh::intersect(const Ray& ray, RayHit* hit) const {
  if (!validRay(ray)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray = toRtcRay(ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit->t = rh.ray.tfar;
  if (rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) {
    hit->instance = kNoInstance;
    hit->triangle = rh.hit.primID;
  } else {
    hit->instance = rh.hit.instID[0] - 1;
    hit->triangle = meshFirstTriangle_[hit->instance] + rh.hit.primID;
  }
  hit->b1 = rh.hit.u;
  hit->b2 = rh.hit.v;
  return true;
}

bool EmbreeBvh::occluded(const Ray& ray) const {
  if (!validRay(ray)) return true;  // an unrepresentable segment carries no light
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toRtcRay(ray);
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.f;  // Embree sets tfar = −inf on an occluding hit
}

SurfaceHit makeSurfaceHit(const Scene& scene, const Ray& ray, const RayHit& hit) {
  const PlacedTriangle pt = placedTriangle(scene, hit.instance, hit.triangle);
  const uvec3 tri = pt.index;
  const float b0 = 1.f - hit.b1 - hit.b2;
  const vec3 p0 = pt.p[0], p1 = pt.p[1], p2 = pt.p[2];
  SurfaceHit h;
  h.t = hit.t;
  h.triangle = hit.triangle;
  h.instance = hit.instance;
  h.material = scene.triMaterial[hit.triangle];
  h.light = lightOfTriangle(scene, hit.instance, hit.triangle);
  h.p = b0 * p0 + hit.b1 * p1 + hit.b2 * p2;
  h.errorMagnitude =
      errorMagnitude(b0, hit.b1, hit.b2, pt.magnitude[0], pt.magnitude[1], pt.magnitude[2]);
  vec3 ng = frontFaceCross(pt);
  float len = glm::length(ng);
  ng = len > 0.f ? ng / len : -ray.d;
  h.ng = ng;
  vec3 ns = b0 * pt.n[0] + hit.b1 * pt.n[1] + hit.b2 * pt.n[2];
  float nsLen = glm::length(ns);
  ns = nsLen > 0.f && std::isfinite(nsLen) ? ns / nsLen : ng;
  if (glm::dot(ns, ng) < 0.f) ns = -ns;  // keep the shading normal on the front side
  h.uv0 = b0 * scene.uv0[tri.x] + hit.b1 * scene.uv0[tri.y] + hit.b2 * scene.uv0[tri.z];
  h.uv1 = b0 * scene.uv1[tri.x] + hit.b1 * scene.uv1[tri.y] + hit.b2 * scene.uv1[tri.z];
  if (const Material& m = scene.materials[h.material]; m.normalTexture.present())
    ns = normalMapped(scene, m, pt, ng, ns, h.uv0, h.uv1);
  h.shading = Frame::fromNormal(ns);
  if (!scene.colors.empty())
    h.vertexColor =
        b0 * scene.colors[tri.x] + hit.b1 * scene.colors[tri.y] + hit.b2 * scene.colors[tri.z];
  h.frontFace = glm::dot(ray.d, ng) < 0.f;
  return h;
}

}  // namespace quartet
