#include "bench/performance_report.h"

#include "metrics/cost_profile.h"

#include <cmath>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace quartet {

namespace {

std::string format(const char* pattern, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, v);
  return buffer;
}

double perWall(const PerformanceRow& r) {
  return r.wallSeconds > 0.0 ? static_cast<double>(r.count) / r.wallSeconds : 0.0;
}
double perCpu(const PerformanceRow& r) {
  return r.cpuSeconds > 0.0 ? static_cast<double>(r.count) / r.cpuSeconds : 0.0;
}
// Appends " text |" to a table row. (Not `" " + text + " |"`: gcc 12 warns falsely on that
// pattern with -Wrestrict.)
void addCell(std::string& row, const std::string& text) {
  row += ' ';
  row += text;
  row += " |";
}

std::string millions(double perSecond) {
  return format("%.3g", perSecond * 1e-6);
}

std::string sizeLabel(int width, int height) {
  return width == height ? std::to_string(width) + "²"
                         : std::to_string(width) + "×" + std::to_string(height);
}

std::vector<const PerformanceRow*> ofKind(const std::vector<PerformanceRow>& rows,
                                          PerformanceKind kind) {
  std::vector<const PerformanceRow*> out;
  for (const PerformanceRow& r : rows)
    if (r.kind == kind) out.push_back(&r);
  return out;
}

std::string kernelLabel(const std::string& method) {
  if (method == "embree-raw") return "raw Embree loop (rtcIntersect1 only)";
  if (method == "pt") return "path tracer, kernel for the scene's effects";
  if (method == "pt-generic") return "path tracer, kernel for all effects";
  return method;
}

std::string raysSection(const std::vector<const PerformanceRow*>& rays, int bounces) {
  const PerformanceRow& first = *rays.front();
  std::string md =
      "\n### Rays per second\n\nOne thread, " + sizeLabel(first.width, first.height) +
      ", interleaved pass by pass. The raw loop traces a camera ray and up to " +
      std::to_string(bounces) +
      " cosine-distributed bounces per pixel with nothing but Embree calls; the path "
      "tracer (next-event estimation and MIS, up to " +
      std::to_string(bounces + 1) +
      " scattering events) counts its closest-hit and shadow rays alike. Its rate over "
      "the raw loop's, per CPU-second, is roughly the share of its time that goes to "
      "traversal rather than to shading, sampling and bookkeeping.\n\n"
      "| scene | kernel | rays | CPU s | Mrays/s per CPU-second | Mrays/s (wall) | "
      "vs raw Embree |\n|---|---|---|---|---|---|---|\n";
  std::map<std::string, double> rawRate;
  for (const PerformanceRow* r : rays)
    if (r->method == "embree-raw") rawRate[r->scene] = perCpu(*r);
  for (const PerformanceRow* r : rays) {
    const auto raw = rawRate.find(r->scene);
    const std::string ratio =
        raw != rawRate.end() && raw->second > 0.0 ? format("%.2f", perCpu(*r) / raw->second) : "–";
    md += "| " + r->scene + " | " + kernelLabel(r->method) + " | " + std::to_string(r->count) +
          " | " + format("%.3g", r->cpuSeconds) + " | " + millions(perCpu(*r)) + " | " +
          millions(perWall(*r)) + " | " + ratio + " |\n";
  }
  return md;
}

std::string throughputSection(const std::vector<const PerformanceRow*>& rows) {
  const PerformanceRow& first = *rows.front();
  std::string md =
      "\n### Light sub-paths per second\n\nWhole iterations (camera pass, hash grid, chains, "
      "film update) at " +
      sizeLabel(first.width, first.height) +
      " over the light sub-paths they traced and evaluated against the hash grid, every chain's "
      "proposals included (so a chained method traces more than M per iteration); pt counts "
      "camera paths. All methods and thread counts of a scene were alive at once and interleaved "
      "in equal time slices. \"Per path vs sppm\" is a method's wall time per path over uniform "
      "SPPM's at the same thread count: what its chains cost on top of independent sampling.\n\n"
      "| scene | method | threads | iterations | paths | wall s | s/iteration | Mpaths/s | "
      "Mpaths per CPU-second | per path vs sppm |\n|---|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, int>, double> sppmRate;
  for (const PerformanceRow* r : rows)
    if (r->method == "sppm") sppmRate[{r->scene, r->threads}] = perWall(*r);
  for (const PerformanceRow* r : rows) {
    std::string relative = "–";
    const auto base = sppmRate.find({r->scene, r->threads});
    if (r->unit == "light_paths" && base != sppmRate.end() && perWall(*r) > 0.0)
      relative = format("%.2f", base->second / perWall(*r));
    md += "| " + r->scene + " | " + r->method + " | " + std::to_string(r->threads) + " | " +
          std::to_string(r->steps) + " | " + std::to_string(r->count) + " | " +
          format("%.3g", r->wallSeconds) + " | " +
          format("%.3g", r->steps > 0 ? r->wallSeconds / static_cast<double>(r->steps) : 0.0) +
          " | " + millions(perWall(*r)) + " | " + millions(perCpu(*r)) + " | " + relative + " |\n";
  }
  return md;
}

// The light passes alone (PerformanceKind::LightPass), against uniform SPPM's light pass at the
// same thread count and, per thread, against the raw Embree loop's rays per CPU-second on the
// same scene (the Rays rows, one thread): how near a light pass runs to the traversal's rate.
std::string lightPassSection(const std::vector<const PerformanceRow*>& rows,
                             const std::vector<const PerformanceRow*>& rays) {
  std::map<std::string, double> rawRate;
  for (const PerformanceRow* r : rays)
    if (r->method == "embree-raw") rawRate[r->scene] = perCpu(*r);
  struct Side {
    const PerformanceRow* paths = nullptr;
    const PerformanceRow* rays = nullptr;
  };
  std::vector<std::tuple<std::string, std::string, int>> order;
  std::map<std::tuple<std::string, std::string, int>, Side> sides;
  for (const PerformanceRow* r : rows) {
    const auto key = std::make_tuple(r->scene, r->method, r->threads);
    if (!sides.count(key)) order.push_back(key);
    (r->unit == "rays" ? sides[key].rays : sides[key].paths) = r;
  }
  std::map<std::pair<std::string, int>, const Side*> sppm;
  for (const auto& [key, side] : sides)
    if (std::get<1>(key) == "sppm" && side.paths)
      sppm[{std::get<0>(key), std::get<2>(key)}] = &side;
  std::string md =
      "\n### The light pass alone\n\nThe same iterations' light passes only (the chains, the "
      "gather and the splats; no camera pass, grid or film). \"Paths/s vs sppm\" is a method's "
      "light-pass paths per second over uniform SPPM's at the same thread count; its paths are "
      "longer and deposit more (the rays and deposits per path say by how much). \"vs raw "
      "Embree\" is the light pass's rays per second per thread over the raw loop's rays per "
      "CPU-second on the same scene (Rays per second above).\n\n"
      "| scene | method | threads | light-pass s | Mpaths/s | paths/s vs sppm | rays per path | "
      "deposits per path | Mrays/s | vs raw Embree |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const Side& s = sides[key];
    if (!s.paths) continue;
    const PerformanceRow& p = *s.paths;
    const double paths = static_cast<double>(p.count);
    std::string relative = "–";
    if (const auto base = sppm.find({p.scene, p.threads});
        base != sppm.end() && perWall(*base->second->paths) > 0.0)
      relative = format("%.2f", perWall(p) / perWall(*base->second->paths));
    std::string rayRate = "–", vsRaw = "–", perPath = "–";
    if (s.rays && paths > 0.0) {
      perPath = format("%.2f", static_cast<double>(s.rays->count) / paths);
      rayRate = millions(perWall(*s.rays));
      if (const auto raw = rawRate.find(p.scene); raw != rawRate.end() && raw->second > 0.0)
        vsRaw = format("%.2f", perWall(*s.rays) / p.threads / raw->second);
    }
    md += "| " + p.scene + " | " + p.method + " | " + std::to_string(p.threads) + " | " +
          format("%.3g", p.wallSeconds) + " | " + millions(perWall(p)) + " | " + relative + " | " +
          perPath + " | " +
          (paths > 0.0 ? format("%.2f", static_cast<double>(p.deposits) / paths) : "–") + " | " +
          rayRate + " | " + vsRaw + " |\n";
  }
  return md;
}

// The cost table (PerformanceKind::Cost): CPU µs per light path of each component, its share of
// the samples times the CPU seconds of the same iterations (the throughput rows, which also give
// the paths).
std::string costSection(const std::vector<const PerformanceRow*>& costs,
                        const std::vector<const PerformanceRow*>& throughput) {
  using Key = std::tuple<std::string, std::string, int>;
  std::map<Key, const PerformanceRow*> runs;
  for (const PerformanceRow* r : throughput)
    if (r->unit == "light_paths") runs[{r->scene, r->method, r->threads}] = r;
  std::vector<Key> order;
  std::map<Key, std::map<std::string, uint64_t>> samples;
  for (const PerformanceRow* r : costs) {
    const Key key{r->scene, r->method, r->threads};
    if (!samples.count(key)) order.push_back(key);
    samples[key][r->unit] += r->count;
  }
  std::vector<std::string> outside, inside;
  // LightPass is a phase only: within it every sample takes its thread's mark. Other is the
  // phase outside every marked one (statistics, between iterations): outside too.
  for (int c = 0; c < kCostComponents; ++c) {
    if (c == static_cast<int>(CostComponent::LightPass)) continue;
    const bool out = c < static_cast<int>(CostComponent::LightPass) ||
                     c == static_cast<int>(CostComponent::Other);
    (out ? outside : inside).push_back(costComponentName(static_cast<CostComponent>(c)));
  }
  std::string md =
      "\n### Where a light path's time goes\n\nCPU µs per light path of each component over the "
      "timed iterations above: CPU-time samples (SIGPROF) give each component's share of the "
      "iterations' CPU seconds; the light pass's threads mark the component they are in with one "
      "byte store (renderer/metrics/cost_profile.h). \"Outside\" is the camera pass, radius "
      "probe, grid, importances, seeding, film update and statistics per light path; the rest is "
      "the light "
      "pass (primary samples: fresh draws or mutations; gather: grid candidates, the hit test and "
      "each deposit's contribution; targets: T_c and photon counts). A share of n samples is "
      "good to about ±√n.\n\n| scene | method | threads | samples | outside |";
  for (const std::string& c : inside) addCell(md, c);
  md += " light pass |\n|---|---|---|---|---|";
  for (size_t i = 0; i <= inside.size(); ++i) md += "---|";
  md += "\n";
  for (const Key& key : order) {
    const auto run = runs.find(key);
    if (run == runs.end() || run->second->count == 0) continue;
    const std::map<std::string, uint64_t>& n = samples[key];
    uint64_t total = 0;
    for (const auto& [name, count] : n) total += count;
    if (total == 0) continue;
    const double usPerSample =
        run->second->cpuSeconds * 1e6 / double(total) / double(run->second->count);
    auto perPath = [&](uint64_t count) { return format("%.3f", double(count) * usPerSample); };
    uint64_t out = 0, light = 0;
    for (const std::string& c : outside)
      if (const auto it = n.find(c); it != n.end()) out += it->second;
    std::string row = "| " + std::get<0>(key) + " | " + std::get<1>(key) + " | " +
                      std::to_string(std::get<2>(key)) + " | " + std::to_string(total) + " |";
    addCell(row, perPath(out));
    for (const std::string& c : inside) {
      const auto it = n.find(c);
      const uint64_t count = it != n.end() ? it->second : 0;
      light += count;
      addCell(row, perPath(count));
    }
    addCell(row, perPath(light));
    md += row + "\n";
  }
  return md;
}

std::string scalingSection(const std::vector<const PerformanceRow*>& rows) {
  std::set<int> threads;
  std::vector<std::pair<std::string, std::string>> order;  // (scene, method) as first seen
  std::map<std::pair<std::string, std::string>, std::map<int, const PerformanceRow*>> runs;
  for (const PerformanceRow* r : rows) {
    threads.insert(r->threads);
    const auto key = std::make_pair(r->scene, r->method);
    if (!runs.count(key)) order.push_back(key);
    runs[key][r->threads] = r;
  }
  if (threads.size() < 2) return {};
  const int lo = *threads.begin(), hi = *threads.rbegin();
  std::string md = "\n### Scaling from " + std::to_string(lo) + " to " + std::to_string(hi) +
                   " threads\n\nWall-clock paths per second of the runs above. \"Cores busy\" is "
                   "the process's CPU time over wall time in the " +
                   std::to_string(hi) +
                   "-thread runs: below the thread count, other work held the cores, and the "
                   "speed-up is a lower bound of what idle cores give.\n\n| scene | method |";
  std::string rule = "|---|---|";
  for (int t : threads) {
    addCell(md, "Mpaths/s, " + std::to_string(t) + (t == 1 ? " thread" : " threads"));
    rule += "---|";
  }
  md += " speed-up |";
  addCell(md, "cores busy, " + std::to_string(hi) + " threads");
  md += "\n" + rule + "---|---|\n";
  for (const auto& key : order) {
    const std::map<int, const PerformanceRow*>& byThreads = runs[key];
    md += "| " + key.first + " | " + key.second + " |";
    for (int t : threads) {
      const auto it = byThreads.find(t);
      addCell(md, it == byThreads.end() ? std::string("–") : millions(perWall(*it->second)));
    }
    const auto a = byThreads.find(lo), b = byThreads.find(hi);
    const bool both = a != byThreads.end() && b != byThreads.end() && perWall(*a->second) > 0.0;
    addCell(md,
            both ? format("%.2f×", perWall(*b->second) / perWall(*a->second)) : std::string("–"));
    const bool busy = b != byThreads.end() && b->second->wallSeconds > 0.0;
    addCell(md, busy ? format("%.2f", b->second->cpuSeconds / b->second->wallSeconds)
                     : std::string("–"));
    md += '\n';
  }
  return md;
}

std::string memorySection(const std::vector<const PerformanceRow*>& rows) {
  std::set<std::pair<long long, std::pair<int, int>>> sizes;        // ordered by pixel count
  using Key = std::pair<std::string, std::pair<std::string, int>>;  // scene, method, threads
  std::vector<Key> order;
  std::map<Key, std::map<std::pair<int, int>, uint64_t>> peak;
  for (const PerformanceRow* r : rows) {
    sizes.insert({static_cast<long long>(r->width) * r->height, {r->width, r->height}});
    const Key key{r->scene, {r->method, r->threads}};
    if (!peak.count(key)) order.push_back(key);
    peak[key][{r->width, r->height}] = r->peakRssBytes;
  }
  std::string md =
      "\n### Peak memory against resolution\n\nPeak resident set (MiB) of one quartet-render "
      "process per method and size, rendering one iteration (pt: one sample per pixel): "
      "start-up, scene, BVH and the per-pixel state together. \"Bytes per pixel\" is the growth "
      "from the row's smallest size to its largest over the pixels added.\n\n"
      "| scene | method | threads |";
  std::string rule = "|---|---|---|";
  for (const auto& s : sizes) {
    addCell(md, sizeLabel(s.second.first, s.second.second));
    rule += "---|";
  }
  md += " bytes per pixel |\n" + rule + "---|\n";
  for (const Key& key : order) {
    const auto& bySize = peak[key];
    md += "| " + key.first + " | " + key.second.first + " |";
    addCell(md, key.second.second == 0 ? std::string("all") : std::to_string(key.second.second));
    for (const auto& s : sizes) {
      const auto it = bySize.find(s.second);
      addCell(md, it == bySize.end() ? std::string("–")
                                     : format("%.1f", static_cast<double>(it->second) / 1048576.0));
    }
    // From the row's own smallest size to its largest (the 4K budget run is fourchain's alone).
    const std::pair<long long, std::pair<int, int>>*small = nullptr, *large = nullptr;
    for (const auto& size : sizes)
      if (bySize.count(size.second)) {
        if (!small) small = &size;
        large = &size;
      }
    std::string slope = "–";
    if (small && large && large->first > small->first)
      slope = format("%.0f", (static_cast<double>(bySize.at(large->second)) -
                              static_cast<double>(bySize.at(small->second))) /
                                 static_cast<double>(large->first - small->first));
    addCell(md, slope);
    md += '\n';
  }
  for (const PerformanceRow* r : rows)
    if (r->method == "fourchain" && r->width == kMemoryBudgetWidth &&
        r->height == kMemoryBudgetHeight)
      md += "\nfourchain at " + sizeLabel(r->width, r->height) + " on " + r->scene + ": " +
            format("%.2f", static_cast<double>(r->peakRssBytes) / 1e9) + " GB peak, " +
            (static_cast<double>(r->peakRssBytes) <= kMemoryBudgetBytes ? "within" : "OVER") +
            " the " + format("%.0f", kMemoryBudgetBytes / 1e9) + " GB budget for a 4K render.\n";
  return md;
}

std::string gatherSection(const std::vector<const PerformanceRow*>& rows) {
  std::string md =
      "\n### Gather cost against image size\n\nOne sppm iteration's light pass per size (2 "
      "threads unless said): µs per light path, deposits per path, and the growth of the cost "
      "per path from the smallest size over the growth of the deposits per path (the goal "
      "is ≤ 1.5: a photon's gather should cost what it deposits, not what the image size "
      "is).\n\n| scene | size | µs per path | deposits per path | cost growth ÷ deposit "
      "growth |\n|---|---|---|---|---|\n";
  std::map<std::string, const PerformanceRow*> smallest;
  for (const PerformanceRow* r : rows) {
    const PerformanceRow*& s = smallest[r->scene];
    if (!s || r->width * r->height < s->width * s->height) s = r;
  }
  auto perPath = [](const PerformanceRow& r) {
    return r.count ? r.wallSeconds / static_cast<double>(r.count) : 0.0;
  };
  auto depositsPerPath = [](const PerformanceRow& r) {
    return r.count ? static_cast<double>(r.deposits) / static_cast<double>(r.count) : 0.0;
  };
  for (const PerformanceRow* r : rows) {
    const PerformanceRow& base = *smallest[r->scene];
    md += "| " + r->scene + " |";
    addCell(md, sizeLabel(r->width, r->height));
    addCell(md, format("%.2f", perPath(*r) * 1e6));
    addCell(md, format("%.1f", depositsPerPath(*r)));
    const double growth =
        perPath(base) > 0.0 && depositsPerPath(base) > 0.0 && depositsPerPath(*r) > 0.0
            ? (perPath(*r) / perPath(base)) / (depositsPerPath(*r) / depositsPerPath(base))
            : 0.0;
    addCell(md, growth > 0.0 ? format("%.2f", growth) : std::string("–"));
    md += '\n';
  }
  return md;
}

// Paths per CPU-second with each effect and without it (the same scene, that effect stripped),
// interleaved: the ratio is what a scene pays for calling for the effect.
// Scenes at users' scale: what a first iteration costs in time and memory against what the scene
// stores and draws.
std::string scaleSection(const std::vector<const PerformanceRow*>& rows) {
  std::string md =
      "\n### Scenes at scale: load time and memory\n\nOne quartet-render process per scene, its "
      "first sppm iteration at " +
      sizeLabel(rows.front()->width, rows.front()->height) +
      ": the load's phases (parse, geometry, BVH, ...), the whole run's wall time and peak "
      "resident set. A mesh drawn more than once is stored once and drawn by instances.\n\n"
      "| scene | stored triangles | drawn triangles | instances | load s | wall s | peak MiB | "
      "bytes per stored triangle |\n|---|---|---|---|---|---|---|---|\n";
  for (const PerformanceRow* r : rows) {
    md += "|";
    addCell(md, r->scene);
    addCell(md, std::to_string(r->storedTriangles));
    addCell(md, std::to_string(r->count));
    addCell(md, std::to_string(r->instances));
    addCell(md, format("%.2f", r->loadSeconds));
    addCell(md, format("%.2f", r->wallSeconds));
    addCell(md, format("%.1f", static_cast<double>(r->peakRssBytes) / 1048576.0));
    addCell(md, r->storedTriangles > 0 ? format("%.0f", static_cast<double>(r->peakRssBytes) /
                                                            static_cast<double>(r->storedTriangles))
                                       : std::string("–"));
    md += "\n";
  }
  return md;
}

std::string effectSection(const std::vector<const PerformanceRow*>& on,
                          const std::vector<const PerformanceRow*>& off) {
  std::string md =
      "\n### Cost of each effect\n\nPaths per CPU-second on a scene that uses the effect and "
      "on the same scene with it stripped (1 thread, interleaved); cost = how much longer a "
      "path takes with it (noise on shared cores is a few percent either way, and the stripped "
      "scene's paths differ — other albedo, no holes — so a small negative cost is no gain). "
      "A scene without "
      "the effect pays at most a branch for it: absorption is compiled out of the kernels, the "
      "alpha-mask filter is not installed, an environment is a null pointer.\n\n| effect | scene | "
      "method | paths/s with | "
      "paths/s without | cost |\n|---|---|---|---|---|---|\n";
  auto rate = [](const PerformanceRow& r) {
    const double seconds = r.cpuSeconds > 0.0 ? r.cpuSeconds : r.wallSeconds;
    return seconds > 0.0 ? static_cast<double>(r.count) / seconds : 0.0;
  };
  for (const PerformanceRow* with : on) {
    const PerformanceRow* without = nullptr;
    for (const PerformanceRow* r : off)
      if (r->effect == with->effect && r->scene == with->scene && r->method == with->method)
        without = r;
    md += "| " + with->effect + " | " + with->scene + " | " + with->method + " |";
    addCell(md, format("%.3g", rate(*with)));
    addCell(md, without ? format("%.3g", rate(*without)) : std::string("–"));
    const double cost =
        without && rate(*with) > 0.0 ? rate(*without) / rate(*with) - 1.0 : std::nan("");
    addCell(md, std::isfinite(cost) ? format("%+.0f%%", 100.0 * cost) : std::string("–"));
    md += '\n';
  }
  return md;
}

}  // namespace

std::string formatPerformanceReport(const std::vector<PerformanceRow>& rows,
                                    const PerformanceContext& c) {
  std::string md = "\n## Performance\n\nMeasured on " + std::to_string(c.hardwareThreads) +
                   " hardware threads" +
                   (c.loadAverage.empty() ? std::string()
                                          : " (load average " + c.loadAverage + " at the start)") +
                   "; the section took " + format("%.0f", c.elapsedSeconds) + " s of its " +
                   format("%.0f", c.budgetSeconds) +
                   " s budget. Compared sides ran interleaved in one process, so load from other "
                   "work falls on all alike and the ratios hold better than the absolute rates. "
                   "The raw counts and seconds are in performance.csv.\n";
  if (const auto rays = ofKind(rows, PerformanceKind::Rays); !rays.empty())
    md += raysSection(rays, c.rayBounces);
  if (const auto paths = ofKind(rows, PerformanceKind::Throughput); !paths.empty()) {
    md += throughputSection(paths);
    if (const auto light = ofKind(rows, PerformanceKind::LightPass); !light.empty()) {
      md += lightPassSection(light, ofKind(rows, PerformanceKind::Rays));
      if (const auto costs = ofKind(rows, PerformanceKind::Cost); !costs.empty())
        md += costSection(costs, paths);
    }
    md += scalingSection(paths);
  }
  if (const auto gather = ofKind(rows, PerformanceKind::Gather); !gather.empty())
    md += gatherSection(gather);
  if (const auto on = ofKind(rows, PerformanceKind::EffectOn); !on.empty())
    md += effectSection(on, ofKind(rows, PerformanceKind::EffectOff));
  if (const auto memory = ofKind(rows, PerformanceKind::Memory); !memory.empty())
    md += memorySection(memory);
  if (const auto scale = ofKind(rows, PerformanceKind::Scale); !scale.empty())
    md += scaleSection(scale);
  return md;
}

}  // namespace quartet
