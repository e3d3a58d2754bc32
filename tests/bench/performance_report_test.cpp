#include "bench/performance_report.h"

#include <gtest/gtest.h>

namespace quartet {
namespace {

constexpr uint64_t kMiB = 1048576;

PerformanceRow rays(const std::string& method, uint64_t count, double cpu, double wall) {
  return {PerformanceKind::Rays, "box", method, 1, 64, 64, 4, count, "rays", wall, cpu, 0, 0, {}};
}
PerformanceRow paths(const std::string& method, int threads, uint64_t count, double wall) {
  return {PerformanceKind::Throughput,
          "box",
          method,
          threads,
          64,
          64,
          10,
          count,
          method == "pt" ? "camera_paths" : "light_paths",
          wall,
          wall * threads,
          0,
          0,
          {}};
}
PerformanceRow memory(const std::string& method, int size, uint64_t bytes) {
  return {PerformanceKind::Memory, "box", method, 0, size, size, 1, 0, "", 1.0, 0.0, bytes, 0, {}};
}

// A 64² row of one side (10 iterations) of the light-pass and cost kinds.
PerformanceRow sideRow(PerformanceKind kind, const std::string& method, int threads,
                       const std::string& unit, uint64_t count, double wall, uint64_t deposits) {
  return {kind, "box", method, threads, 64, 64, 10, count, unit, wall, 0.0, 0, deposits, {}};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PerformanceReport, RatesAndRatiosComeFromTheRows) {
  const std::vector<PerformanceRow> rows{
      rays("embree-raw", 2000000, 1.0, 2.0),
      rays("pt", 1000000, 1.0, 2.0),
      paths("sppm", 1, 1000000, 1.0),
      paths("sppm", 2, 1800000, 1.0),
      paths("fourchain", 1, 500000, 1.0),
      paths("pt", 1, 400000, 2.0),
      paths("pt", 2, 300000, 1.0),
      memory("sppm", 256, 64 * kMiB),
      memory("sppm", 1024, 64 * kMiB + 1000ull * (1024 * 1024 - 256 * 256)),
      memory("pt", 512, 40 * kMiB),
  };
  PerformanceContext c;
  c.hardwareThreads = 2;
  c.loadAverage = "1.5 1.2 0.9";
  c.budgetSeconds = 60;
  c.elapsedSeconds = 71.4;
  c.rayBounces = 4;
  const std::string md = formatPerformanceReport(rows, c);
  EXPECT_EQ(md.rfind("\n## Performance\n", 0), 0u) << md;
  EXPECT_TRUE(contains(md, "2 hardware threads (load average 1.5 1.2 0.9 at the start)")) << md;
  EXPECT_TRUE(contains(md, "took 71 s of its 60 s budget")) << md;
  // Rays: Mrays per CPU-second, per wall second, ratio to the raw loop.
  EXPECT_TRUE(
      contains(md, "| box | raw Embree loop (rtcIntersect1 only) | 2000000 | 1 | 2 | 1 | 1.00 |"))
      << md;
  EXPECT_TRUE(contains(
      md, "| box | path tracer, kernel for the scene's effects | 1000000 | 1 | 1 | 0.5 | 0.50 |"))
      << md;
  EXPECT_TRUE(contains(md, "up to 4 cosine-distributed bounces")) << md;
  // Paths: s/iteration, Mpaths/s (wall), per CPU-second, cost per path over sppm's.
  EXPECT_TRUE(contains(md, "| box | fourchain | 1 | 10 | 500000 | 1 | 0.1 | 0.5 | 0.5 | 2.00 |"))
      << md;
  EXPECT_TRUE(contains(md, "| box | sppm | 2 | 10 | 1800000 | 1 | 0.1 | 1.8 | 0.9 | 1.00 |")) << md;
  EXPECT_TRUE(contains(md, "| box | pt | 1 | 10 | 400000 | 2 | 0.2 | 0.2 | 0.2 | – |")) << md;
  // Scaling: a column per thread count, speed-up of the most threads over the fewest, and the
  // CPU over wall time of the most threads' run (paths() charges threads x wall).
  EXPECT_TRUE(contains(md, "### Scaling from 1 to 2 threads")) << md;
  EXPECT_TRUE(contains(md, "| box | sppm | 1 | 1.8 | 1.80× | 2.00 |")) << md;
  EXPECT_TRUE(contains(md, "| box | fourchain | 0.5 | – | – | – |")) << md;
  EXPECT_TRUE(contains(md, "| box | pt | 0.2 | 0.3 | 1.50× | 2.00 |")) << md;
  // Memory: MiB per size (columns in pixel order), growth in bytes per added pixel.
  EXPECT_TRUE(contains(md, "| scene | method | threads | 256² | 512² | 1024² | bytes per pixel |"))
      << md;
  EXPECT_TRUE(contains(md, "| box | sppm | all | 64.0 | – | 1001.5 | 1000 |")) << md;
  EXPECT_TRUE(contains(md, "| box | pt | all | – | 40.0 | – | – |")) << md;
}

// The 4K budget line: fourchain at 3840×2160 against 3 GB, said within or over.
TEST(PerformanceReport, TheFourKRunIsJudgedAgainstItsBudget) {
  PerformanceRow within = memory("fourchain", 256, 100 * 1048576ull);
  PerformanceRow big = within;
  big.width = kMemoryBudgetWidth;
  big.height = kMemoryBudgetHeight;
  big.peakRssBytes = 2920000000ull;
  std::string md = formatPerformanceReport({within, big}, {});
  EXPECT_TRUE(contains(
      md, "fourchain at 3840×2160 on box: 2.92 GB peak, within the 3 GB budget for a 4K render"))
      << md;
  big.peakRssBytes = 3100000000ull;
  md = formatPerformanceReport({within, big}, {});
  EXPECT_TRUE(contains(md, "3.10 GB peak, OVER the 3 GB budget")) << md;
  md = formatPerformanceReport({within}, {});
  EXPECT_FALSE(contains(md, "budget for a 4K render")) << md;
}

TEST(PerformanceReport, SectionsWithoutRowsAreLeftOut) {
  const std::string md = formatPerformanceReport({paths("sppm", 1, 100, 1.0)}, {});
  EXPECT_TRUE(contains(md, "### Light sub-paths per second")) << md;
  EXPECT_FALSE(contains(md, "### Rays per second")) << md;
  EXPECT_FALSE(contains(md, "### Scaling")) << md;  // one thread count: nothing to compare
  EXPECT_FALSE(contains(md, "### Peak memory")) << md;
  EXPECT_FALSE(contains(md, "load average")) << md;
  const std::string none = formatPerformanceReport({}, {});
  EXPECT_TRUE(contains(none, "## Performance")) << none;
  EXPECT_FALSE(contains(none, "###")) << none;
}

TEST(PerformanceReport, ZeroTimesGiveNoInfiniteRates) {
  const std::string md = formatPerformanceReport(
      {rays("embree-raw", 10, 0.0, 0.0), rays("pt", 10, 0.0, 0.0), paths("sppm", 1, 10, 0.0)}, {});
  EXPECT_FALSE(contains(md, "inf")) << md;
  EXPECT_FALSE(contains(md, "nan")) << md;
}

}  // namespace
}  // namespace quartet

namespace quartet {
namespace {

PerformanceRow gather(int size, uint64_t paths, uint64_t deposits, double seconds) {
  PerformanceRow r{PerformanceKind::Gather, "room",  "sppm", 2, size, size, 1, paths,
                   "light_paths",           seconds, 0.0,    0, 0,    {}};
  r.deposits = deposits;
  return r;
}

// The effect table: paths per CPU-second with and without, and the cost as their ratio − 1.
TEST(PerformanceReport, EffectCostIsTheRateWithoutOverTheRateWith) {
  PerformanceRow on{PerformanceKind::EffectOn,
                    "leaves",
                    "pt",
                    1,
                    64,
                    64,
                    3,
                    1000,
                    "camera_paths",
                    1.0,
                    2.0,
                    0,
                    0,
                    "alpha-mask"};
  PerformanceRow off = on;
  off.kind = PerformanceKind::EffectOff;
  off.count = 1300;  // 650 paths/s against 500: the mask costs 30%
  const std::string md = formatPerformanceReport({on, off}, PerformanceContext{});
  EXPECT_TRUE(contains(md, "### Cost of each effect")) << md;
  EXPECT_TRUE(contains(md, "| alpha-mask | leaves | pt | 500 | 650 | +30% |")) << md;
}

// The growth column: (cost per path ÷ the smallest size's) ÷ (deposits per path ÷ the
// smallest size's). 128²: 2 µs, 6 deposits; 1024²: 16 µs, 48 deposits → 8 ÷ 8 = 1.00; 512²:
// 12 µs, 24 deposits → 6 ÷ 4 = 1.50.
// The light pass alone: paths per second against sppm's at the same thread count, rays and
// deposits per path, and rays per second per thread against the raw loop's per CPU-second.
TEST(PerformanceReport, LightPassRatesComeFromTheLightPassRows) {
  auto lightPass = [](const std::string& method, int threads, const char* unit, uint64_t count,
                      double wall, uint64_t deposits) {
    return sideRow(PerformanceKind::LightPass, method, threads, unit, count, wall, deposits);
  };
  const std::vector<PerformanceRow> rows{
      rays("embree-raw", 8000000, 1.0, 1.0),  // 8 Mrays per CPU-second
      paths("sppm", 2, 1000000, 1.0),
      paths("fourchain", 2, 1000000, 2.0),
      lightPass("sppm", 2, "light_paths", 1000000, 0.5, 3000000),
      lightPass("sppm", 2, "rays", 3000000, 0.5, 3000000),
      lightPass("fourchain", 2, "light_paths", 1000000, 1.25, 6000000),
      lightPass("fourchain", 2, "rays", 4000000, 1.25, 6000000),
  };
  PerformanceContext c;
  const std::string md = formatPerformanceReport(rows, c);
  EXPECT_TRUE(contains(md, "### The light pass alone")) << md;
  // sppm: 2 Mpaths/s, 3 rays and 3 deposits per path, 6 Mrays/s = 3 per thread = 0.38 of raw.
  EXPECT_TRUE(contains(md, "| box | sppm | 2 | 0.5 | 2 | 1.00 | 3.00 | 3.00 | 6 | 0.38 |")) << md;
  // fourchain: 0.8 Mpaths/s = 0.40 of sppm's, 4 rays and 6 deposits per path, 3.2 Mrays/s.
  EXPECT_TRUE(
      contains(md, "| box | fourchain | 2 | 1.25 | 0.8 | 0.40 | 4.00 | 6.00 | 3.2 | 0.20 |"))
      << md;
}

// The cost table: CPU µs per light path = a component's share of the samples × the throughput
// row's CPU seconds / its paths; phases outside the light pass summed into one column. Here
// 2 CPU-s over 1e6 paths and 800 samples: 0.0025 µs per sample per path.
TEST(PerformanceReport, CostTableIsSamplesPerLightPath) {
  auto row = [](PerformanceKind kind, const std::string& unit, uint64_t count) {
    return sideRow(kind, "fourchain", 1, unit, count, 1.0, 0);
  };
  const std::vector<PerformanceRow> rows{
      paths("fourchain", 1, 1000000, 2.0),
      row(PerformanceKind::LightPass, "light_paths", 1000000),
      row(PerformanceKind::LightPass, "rays", 3000000),
      row(PerformanceKind::Cost, "camera pass", 100),  // 0.1 µs per path
      row(PerformanceKind::Cost, "film update", 50),   // + 0.05
      row(PerformanceKind::Cost, "trace", 400),        // 0.4
      row(PerformanceKind::Cost, "gather", 250),       // 0.25
  };
  const std::string md = formatPerformanceReport(rows, PerformanceContext{});
  EXPECT_TRUE(contains(md, "### Where a light path's time goes")) << md;
  EXPECT_TRUE(contains(md, "| box | fourchain | 1 | 800 | 0.375 | 0.000 | 0.000 | 1.000 |")) << md;
  EXPECT_TRUE(contains(md, "| 0.625 |")) << md;
  EXPECT_TRUE(contains(md, " 1.625 |\n")) << md;  // the light pass's total
}

TEST(PerformanceReport, GatherGrowthIsCostGrowthOverDepositGrowth) {
  const std::string md =
      formatPerformanceReport({gather(128, 1000, 6000, 0.002), gather(512, 1000, 24000, 0.012),
                               gather(1024, 1000, 48000, 0.016)},
                              {});
  EXPECT_TRUE(contains(md, "### Gather cost against image size")) << md;
  EXPECT_TRUE(contains(md, "| room | 128² | 2.00 | 6.0 | 1.00 |")) << md;
  EXPECT_TRUE(contains(md, "| room | 512² | 12.00 | 24.0 | 1.50 |")) << md;
  EXPECT_TRUE(contains(md, "| room | 1024² | 16.00 | 48.0 | 1.00 |")) << md;
}

}  // namespace

// Scale rows: one line per scene with stored and drawn triangles, instances, load, wall and peak,
// and the peak per stored triangle.
TEST(PerformanceReport, ScaleRowsGetTheirOwnTable) {
  PerformanceRow r{PerformanceKind::Scale,
                   "hall",
                   "sppm",
                   2,
                   256,
                   144,
                   1,
                   22480000,
                   "drawn_triangles",
                   2.25,
                   0.0,
                   300 * kMiB,
                   0,
                   {},
                   2000000,
                   1000,
                   1.5};
  const std::string md = formatPerformanceReport({r}, PerformanceContext{});
  EXPECT_TRUE(contains(md, "### Scenes at scale: load time and memory")) << md;
  EXPECT_TRUE(contains(md, "| hall | 2000000 | 22480000 | 1000 | 1.50 | 2.25 | 300.0 | 157 |"))
      << md;
}

}  // namespace quartet
