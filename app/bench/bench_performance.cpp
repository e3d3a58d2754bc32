#include "bench_performance.h"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "bench/bench_clock.h"
#include "bench/memory_probe.h"
#include "bench/performance_report.h"
#include "bench/throughput_probe.h"
#include "integrator/render_memory.h"
#include "scene/camera_select.h"
#include "scene/embree_bvh.h"
#include "scene/gltf_loader.h"

namespace quartet {

namespace fs = std::filesystem;

namespace {

constexpr int kRayBounces = 4;
constexpr int kScalingThreads[] = {1, 2};

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return {};
  return one + " " + five + " " + fifteen;
}

// The memory runs' outputs live in a fresh temporary directory, removed however we leave.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "quartet-bench-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error(pattern + ": cannot create a temporary directory");
    path_ = pattern;
  }
  ~TemporaryDirectory() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A share of the budget; none left still runs one round.
InterleaveBudget share(double seconds) {
  InterleaveBudget b;
  if (seconds > 0.0)
    b.seconds = seconds;
  else
    b.maxRounds = 1;
  return b;
}

void note(const PerformanceOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "performance: %s\n", line.c_str());
}

std::string fixed(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

// The timed runs' settings: the bench's size, depth, photons and seeding, for every method (each
// probe sets its threads).
PhotonSettings runSettingsOf(const PerformanceOptions& o) {
  PhotonSettings base = o.settings;
  base.chainImages = false;  // the bench reads the estimate only
  return base;
}

void measureMemory(const PerformanceOptions& o, const std::vector<std::string>& methods,
                   std::vector<PerformanceRow>& rows) {
  struct Run {
    std::string method;
    int width, height;
  };
  std::vector<Run> runs;
  for (const std::string& method : methods)
    for (int size : o.memorySizes) runs.push_back({method, size, size});
  if (o.memory4k) {
    // quartet-render would refuse it on a machine without the memory: said, not failed.
    const RenderFootprint f{false, kMemoryBudgetWidth, kMemoryBudgetHeight, o.settings.threads,
                            false};
    if (const std::string problem = checkRenderMemory(f, "fourchain"); problem.empty())
      runs.push_back({"fourchain", kMemoryBudgetWidth, kMemoryBudgetHeight});
    else
      note(o, "memory budget run skipped: " + problem);
  }
  if (runs.empty()) return;
  const TemporaryDirectory temporary;
  const fs::path& scene = o.scenes.front();
  for (const Run& run : runs) {
    {
      const std::string& method = run.method;
      const std::string size = std::to_string(run.width) + "x" + std::to_string(run.height);
      MemoryRunSettings s;
      s.renderExecutable = o.renderExecutable;
      s.scene = scene;
      s.settings.method = method;
      s.settings.photon = o.settings;
      s.settings.photon.width = run.width;
      s.settings.photon.height = run.height;
      s.outPrefix = temporary.path() / (method + "-" + size);
      const MemoryMeasurement m = measurePeakRss(s);
      PerformanceRow r;
      r.kind = PerformanceKind::Memory;
      r.scene = scene.stem().string();
      r.method = method;
      r.threads = o.settings.threads;
      r.width = run.width;
      r.height = run.height;
      r.steps = static_cast<uint64_t>(s.iterations);
      r.wallSeconds = m.wallSeconds;
      r.peakRssBytes = m.peakRssBytes;
      rows.push_back(r);
      note(o, "memory " + method + " " + size + ": " +
                  fixed("%.1f", static_cast<double>(m.peakRssBytes) / 1048576.0) + " MiB (" +
                  fixed("%.1f", m.wallSeconds) + " s)");
    }
  }
}

void measureScale(const PerformanceOptions& o, std::vector<PerformanceRow>& rows) {
  if (o.scaleScenes.empty()) return;
  const TemporaryDirectory temporary;
  for (const fs::path& scene : o.scaleScenes) {
    MemoryRunSettings s;
    s.renderExecutable = o.renderExecutable;
    s.scene = scene;
    s.settings.method = "sppm";
    s.settings.photon = o.settings;
    s.settings.photon.width = 256;
    s.settings.photon.height = 144;
    s.outPrefix = temporary.path() / ("scale-" + scene.stem().string());
    const MemoryMeasurement m = measurePeakRss(s);
    PerformanceRow r;
    r.kind = PerformanceKind::Scale;
    r.scene = scene.stem().string();
    r.method = "sppm";
    r.threads = o.settings.threads;
    r.width = 256;
    r.height = 144;
    r.steps = 1;
    r.count = m.scene.drawnTriangles;
    r.unit = "drawn_triangles";
    r.wallSeconds = m.wallSeconds;
    r.peakRssBytes = m.peakRssBytes;
    r.storedTriangles = m.scene.storedTriangles;
    r.instances = m.scene.instances;
    r.loadSeconds = m.scene.loadSeconds;
    rows.push_back(r);
    note(o, "scale " + r.scene + ": load " + fixed("%.2f", r.loadSeconds) + " s, " +
                fixed("%.1f", static_cast<double>(m.peakRssBytes) / 1048576.0) + " MiB (" +
                fixed("%.1f", m.wallSeconds) + " s)");
  }
}

// Two iterations per size (the first chooses the radius), the second's light pass timed.
void measureGather(const PerformanceOptions& o, std::vector<PerformanceRow>& rows) {
  for (const fs::path& path : o.gatherScenes) {
    const Scene scene = loadGltfScene(path.string(), o.environment);
    const Camera camera = selectCamera(scene, "", nullptr);
    const EmbreeBvh bvh(scene);
    for (int size : o.gatherSizes) {
      PhotonSettings s = runSettingsOf(o);
      s.width = s.height = size;
      s.threads = 2;
      const std::unique_ptr<ProgressiveIntegrator> run =
          makeIntegrator(scene, bvh, camera, "sppm", s);
      run->step();
      const PhotonStats before = *run->progressiveStats().photon;
      run->step();
      const PhotonStats& after = *run->progressiveStats().photon;
      PerformanceRow r;
      r.kind = PerformanceKind::Gather;
      r.scene = path.stem().string();
      r.method = "sppm";
      r.threads = 2;
      r.width = r.height = size;
      r.steps = 1;
      r.count = after.lightPaths - before.lightPaths;
      r.deposits = after.deposits - before.deposits;
      r.unit = "light_paths";
      r.wallSeconds = after.phaseIteration.lightPass;
      rows.push_back(r);
      note(o, "gather " + r.scene + " " + std::to_string(size) + "²: " +
                  fixed("%.2f", r.wallSeconds / double(std::max<uint64_t>(r.count, 1)) * 1e6) +
                  " µs per path, " +
                  fixed("%.1f", double(r.deposits) / double(std::max<uint64_t>(r.count, 1))) +
                  " deposits per path");
    }
  }
}

void measureScene(const PerformanceOptions& o, const fs::path& path,
                  const std::vector<std::string>& methods, double seconds,
                  std::vector<PerformanceRow>& rows) {
  const std::string name = path.stem().string();
  const Scene scene = loadGltfScene(path.string(), o.environment);
  const Camera camera = selectCamera(scene, "", nullptr);
  const EmbreeBvh bvh(scene);

  RayProbeSettings rs;
  rs.width = o.settings.width;
  rs.height = o.settings.height;
  rs.bounces = kRayBounces;
  rs.budget = share(seconds / 3.0);
  const RayThroughput rays = measureRayThroughput(scene, bvh, camera, rs);
  for (const auto& [method, t] :
       {std::pair{"embree-raw", rays.rawEmbree}, std::pair{"pt", rays.pathTracer},
        std::pair{"pt-generic", rays.genericKernel}})
    rows.push_back({PerformanceKind::Rays,
                    name,
                    method,
                    1,
                    o.settings.width,
                    o.settings.height,
                    t.steps,
                    t.count,
                    "rays",
                    t.wallSeconds,
                    t.cpuSeconds,
                    0,
                    0,
                    {}});
  note(o, name + " rays: path tracer " + fixed("%.2f", rays.pathTracer.perCpuSecond() * 1e-6) +
              " Mrays/s, raw Embree " + fixed("%.2f", rays.rawEmbree.perCpuSecond() * 1e-6) +
              " Mrays/s per CPU-second");

  const PhotonSettings base = runSettingsOf(o);
  std::vector<MethodProbe> probes;
  for (const std::string& m : methods)
    for (int t : kScalingThreads) probes.push_back({m, t});
  for (const MethodThroughput& m :
       measureMethodThroughput(scene, bvh, camera, base, probes, share(seconds * 2.0 / 3.0))) {
    const ProbeTiming& t = m.timing;
    // One row of this side's iterations: kind, count, unit, seconds, deposits.
    auto sideRow = [&](PerformanceKind kind, uint64_t count, std::string unit, double wall,
                       double cpu, uint64_t deposits) {
      rows.push_back({kind,
                      name,
                      m.probe.method,
                      m.probe.threads,
                      o.settings.width,
                      o.settings.height,
                      t.steps,
                      count,
                      std::move(unit),
                      wall,
                      cpu,
                      0,
                      deposits,
                      {}});
    };
    sideRow(PerformanceKind::Throughput, t.count,
            m.probe.method == "pt" ? "camera_paths" : "light_paths", t.wallSeconds, t.cpuSeconds,
            0);
    const LightPassTotals& lp = m.lightPass;
    if (lp.paths > 0) {
      sideRow(PerformanceKind::LightPass, lp.paths, "light_paths", lp.wallSeconds, 0.0,
              lp.deposits);
      sideRow(PerformanceKind::LightPass, lp.rays, "rays", lp.wallSeconds, 0.0, lp.deposits);
      // Every component, sampled or not, so the file's shape does not depend on timing.
      for (int c = 0; c < kCostComponents; ++c)
        sideRow(PerformanceKind::Cost, m.costs[c], costComponentName(static_cast<CostComponent>(c)),
                0.0, 0.0, 0);
    }
    note(o, name + " " + m.probe.method + " " + std::to_string(m.probe.threads) +
                " thread(s): " + fixed("%.3g", t.perWallSecond() * 1e-6) + " Mpaths/s" +
                (lp.wallSeconds > 0.0
                     ? ", light pass " + fixed("%.3g", double(lp.paths) / lp.wallSeconds * 1e-6) +
                           " Mpaths/s, " + fixed("%.2f", double(lp.rays) / double(lp.paths)) +
                           " rays and " + fixed("%.2f", double(lp.deposits) / double(lp.paths)) +
                           " deposits per path"
                     : std::string()));
  }
}

// One effect, a Blender scene that calls for it, and how to strip it from a copy of the scene
// (the stripped copy renders another image; what is compared is the cost of a path).
struct EffectCase {
  Effect effect;
  const char* scene;
  bool environment;  // lit by blender-environment's map too (the effect is the environment)
  void (*strip)(Scene&);
};

void stripEffectBit(Scene& s, Effect e) {
  s.effects.mask &= ~static_cast<uint32_t>(e);
}

const EffectCase kEffectCases[] = {
    {Effect::AlphaMask, "blender-materials.glb", false,
     [](Scene& s) {
       for (Material& m : s.materials) m.alphaMask = false;
       stripEffectBit(s, Effect::AlphaMask);
     }},
    {Effect::Textures, "blender-textures.glb", false,
     [](Scene& s) {
       for (Material& m : s.materials) m.baseColorTexture.texture = -1;
       for (Material& m : s.materials) m.metallicRoughnessTexture.texture = -1;
       stripEffectBit(s, Effect::Textures);
     }},
    {Effect::NormalMaps, "blender-textures.glb", false,
     [](Scene& s) {
       for (Material& m : s.materials) m.normalTexture.texture = -1;
       stripEffectBit(s, Effect::NormalMaps);
     }},
    {Effect::VertexColors, "blender-textures.glb", false,
     [](Scene& s) {
       s.colors.clear();
       stripEffectBit(s, Effect::VertexColors);
     }},
    {Effect::Absorption, "blender-glass.glb", false,
     [](Scene& s) {
       for (Material& m : s.materials) m.attenuationDistance = kInfinity;
       stripEffectBit(s, Effect::Absorption);
     }},
    {Effect::EnvironmentLight, "blender-lights.glb", true,
     [](Scene& s) { setEnvironment(s, EnvironmentSettings{}); }},
};

void measureEffects(const PerformanceOptions& o, double seconds,
                    std::vector<PerformanceRow>& rows) {
  if (o.effectScenes.empty()) return;
  std::vector<const EffectCase*> cases;
  const fs::path world = o.effectScenes / "blender-environment.world.exr";
  for (const EffectCase& c : kEffectCases) {
    fs::path missing;
    if (!fs::exists(o.effectScenes / c.scene))
      missing = o.effectScenes / c.scene;
    else if (c.environment && !fs::exists(world))
      missing = world;
    if (missing.empty())
      cases.push_back(&c);
    else
      note(o, missing.string() + " not found: no cost for " + effectName(c.effect));
  }
  const PhotonSettings base = runSettingsOf(o);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const EffectCase& c = *cases[k];
    EnvironmentSettings sky;
    if (c.environment) sky.file = world;
    const Scene with = loadGltfScene((o.effectScenes / c.scene).string(), sky);
    if (!with.effects.has(c.effect))
      throw std::runtime_error((o.effectScenes / c.scene).string() + " does not use " +
                               effectName(c.effect));
    Scene without = with;
    c.strip(without);
    const Camera camera = selectCamera(with, "", nullptr);
    const EmbreeBvh bvhWith(with), bvhWithout(without);
    std::vector<SceneProbe> sides;
    for (const char* method : {"pt", "sppm"}) {
      sides.push_back({&with, &bvhWith, &camera, {method, 1}});
      sides.push_back({&without, &bvhWithout, &camera, {method, 1}});
    }
    const double left = seconds / static_cast<double>(cases.size());
    const std::vector<ProbeTiming> t = measureSceneThroughput(base, sides, share(left));
    const std::string scene = fs::path(c.scene).stem().string();
    for (std::size_t i = 0; i < sides.size(); ++i) {
      const std::string& method = sides[i].probe.method;
      rows.push_back({i % 2 == 0 ? PerformanceKind::EffectOn : PerformanceKind::EffectOff, scene,
                      method, 1, o.settings.width, o.settings.height, t[i].steps, t[i].count,
                      method == "pt" ? "camera_paths" : "light_paths", t[i].wallSeconds,
                      t[i].cpuSeconds, 0, 0, effectName(c.effect)});
    }
    note(o, std::string(effectName(c.effect)) + " on " + scene + ": pt " +
                fixed("%.3g", t[0].perCpuSecond()) + " vs " + fixed("%.3g", t[1].perCpuSecond()) +
                " paths per CPU-second without it");
  }
}

}  // namespace

PerformanceOutcome measurePerformance(const PerformanceOptions& o) {
  if (o.scenes.empty()) throw std::runtime_error("performance: no scene to measure");
  PerformanceOutcome out;
  out.context.hardwareThreads = static_cast<int>(std::thread::hardware_concurrency());
  out.context.loadAverage = loadAverage();
  out.context.budgetSeconds = o.budgetSeconds;
  out.context.rayBounces = kRayBounces;
  const double start = wallSeconds();

  std::vector<std::string> methods = o.methods;
  if (std::find(methods.begin(), methods.end(), "pt") == methods.end()) methods.push_back("pt");
  measureMemory(o, methods, out.rows);
  measureScale(o, out.rows);
  measureGather(o, out.rows);
  // Memory runs on a loaded machine can take most of the budget; the timed measurements keep at
  // least half of it, or their few rounds would say little. What each scene overran or left is
  // passed on to the scenes after it.
  const double end = std::max(o.budgetSeconds, wallSeconds() - start + o.budgetSeconds / 2.0);
  measureEffects(o, (end - (wallSeconds() - start)) / 6.0, out.rows);
  for (std::size_t k = 0; k < o.scenes.size(); ++k) {
    const double left = end - (wallSeconds() - start);
    measureScene(o, o.scenes[k], methods, left / static_cast<double>(o.scenes.size() - k),
                 out.rows);
  }
  out.context.elapsedSeconds = wallSeconds() - start;
  return out;
}

}  // namespace quartet
