#include "bench/performance_results.h"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace quartet {
namespace {

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no exception";
}

std::vector<PerformanceRow> sampleRows() {
  return {
      {PerformanceKind::Rays,
       "cornell-box",
       "embree-raw",
       1,
       128,
       128,
       9,
       737280,
       "rays",
       0.1,
       1.0 / 3.0,
       0,
       0,
       {}},
      {PerformanceKind::Throughput,
       "odd, \"quoted\" name",
       "fourchain",
       2,
       128,
       96,
       12,
       3600036,
       "light_paths",
       2.718281828459045,
       5.4365636569180902,
       0,
       0,
       {}},
      {PerformanceKind::Throughput,
       "cornell-box",
       "pt",
       1,
       128,
       128,
       40,
       655360,
       "camera_paths",
       1e-9,
       1e300,
       0,
       0,
       {}},
      {PerformanceKind::Memory,
       "cornell-box",
       "sppm",
       0,
       1024,
       1024,
       1,
       0,
       "",
       14.57,
       0.0,
       1135599616,
       0,
       {}},
      {PerformanceKind::Gather,
       "glass-mirror-room",
       "sppm",
       2,
       1024,
       1024,
       1,
       100000,
       "light_paths",
       1.4,
       0.0,
       0,
       5244000,
       {}},
      {PerformanceKind::EffectOn, "blender-materials", "pt", 1, 128, 128, 3, 49152, "camera_paths",
       0.9, 0.85, 0, 0, "alpha-mask"},
      {PerformanceKind::EffectOff, "blender-materials", "pt", 1, 128, 128, 3, 52000, "camera_paths",
       0.9, 0.88, 0, 0, "alpha-mask"},
      {PerformanceKind::LightPass,
       "door-ajar",
       "fourchain",
       2,
       128,
       128,
       12,
       1200000,
       "rays",
       0.75,
       0.0,
       0,
       5400000,
       {}},
      {PerformanceKind::Scale,
       "hall-1000-1000",
       "sppm",
       2,
       256,
       144,
       1,
       22480000,
       "drawn_triangles",
       2.1,
       0.0,
       307000000,
       0,
       {},
       2020480,
       1000,
       1.25},
  };
}

TEST(PerformanceCsv, HeaderAndOneLinePerRow) {
  const std::string csv = formatPerformanceCsv(sampleRows());
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
            "peak_rss_bytes,deposits,effect,stored_triangles,instances,load_seconds");
  EXPECT_NE(csv.find("\nmemory,cornell-box,sppm,0,1024,1024,1,0,,14.57,0,1135599616,0,,0,0,0\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nthroughput,\"odd, \"\"quoted\"\" name\",fourchain,2,128,96,12,"),
            std::string::npos)
      << csv;
  EXPECT_EQ(formatPerformanceCsv({}), std::string(kPerformanceCsvHeader) + "\n");
}

TEST(PerformanceCsv, RoundTripsEveryField) {
  const std::vector<PerformanceRow> rows = sampleRows();
  const std::vector<PerformanceRow> back =
      parsePerformanceCsv(formatPerformanceCsv(rows), "performance.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(back[k].kind, rows[k].kind);
    EXPECT_EQ(back[k].scene, rows[k].scene);
    EXPECT_EQ(back[k].method, rows[k].method);
    EXPECT_EQ(back[k].threads, rows[k].threads);
    EXPECT_EQ(back[k].width, rows[k].width);
    EXPECT_EQ(back[k].height, rows[k].height);
    EXPECT_EQ(back[k].steps, rows[k].steps);
    EXPECT_EQ(back[k].count, rows[k].count);
    EXPECT_EQ(back[k].unit, rows[k].unit);
    // %.17g: the same double, not merely a close one.
    EXPECT_EQ(back[k].wallSeconds, rows[k].wallSeconds);
    EXPECT_EQ(back[k].cpuSeconds, rows[k].cpuSeconds);
    EXPECT_EQ(back[k].peakRssBytes, rows[k].peakRssBytes);
    EXPECT_EQ(back[k].deposits, rows[k].deposits);
    EXPECT_EQ(back[k].effect, rows[k].effect);
    EXPECT_EQ(back[k].storedTriangles, rows[k].storedTriangles);
    EXPECT_EQ(back[k].instances, rows[k].instances);
    EXPECT_EQ(back[k].loadSeconds, rows[k].loadSeconds);
  }
  EXPECT_EQ(back.back().kind, PerformanceKind::Scale);
}

// A performance.csv written before the scale rows' columns still reads, with those 0.
TEST(PerformanceCsv, ReadsTheFourteenColumnFormat) {
  const std::string old =
      "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
      "peak_rss_bytes,deposits,effect\neffect_on,room,pt,1,128,128,1,10,camera_paths,1.5,1.5,0,0,"
      "alpha-mask\n";
  const std::vector<PerformanceRow> rows = parsePerformanceCsv(old, "old.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].effect, "alpha-mask");
  EXPECT_EQ(rows[0].storedTriangles, 0u);
  EXPECT_EQ(rows[0].loadSeconds, 0.0);
}

// A performance.csv written before the effect column still reads, with no effect.
TEST(PerformanceCsv, ReadsTheThirteenColumnFormat) {
  const std::string old =
      "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
      "peak_rss_bytes,deposits\ngather,room,sppm,2,128,128,1,10,light_paths,1.5,0,0,60\n";
  const std::vector<PerformanceRow> rows = parsePerformanceCsv(old, "old.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].deposits, 60u);
  EXPECT_TRUE(rows[0].effect.empty());
}

// A performance.csv written before the deposits column still reads, with deposits 0.
TEST(PerformanceCsv, ReadsTheTwelveColumnFormat) {
  const std::string old =
      "kind,scene,method,threads,width,height,steps,count,unit,wall_seconds,cpu_seconds,"
      "peak_rss_bytes\nmemory,cornell-box,sppm,0,256,256,1,0,,1.5,0,68000000\n";
  const std::vector<PerformanceRow> rows = parsePerformanceCsv(old, "old.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].peakRssBytes, 68000000u);
  EXPECT_EQ(rows[0].deposits, 0u);
  EXPECT_NE(errorOf([&] {
              parsePerformanceCsv(old + "rays,a,b,1,2,3,4,5,rays,0.5,0.5,0,7\n", "o");
            }).find("13 fields, expected 12"),
            std::string::npos);
}

TEST(PerformanceCsv, MalformedInputNamesFileAndLine) {
  const std::string header = std::string(kPerformanceCsvHeader) + "\n";
  const struct {
    std::string text, expected;
  } cases[] = {
      {"kind,scene\n", "p.csv: line 1: "},
      {header + "rays,a,b,1,2,3,4,5,rays,0.5,0.5,0,0\n", "p.csv: line 2: 13 fields, expected 17"},
      {header + "\nrays,a,b,x,2,3,4,5,rays,0.5,0.5,0,0,,0,0,0\n", "p.csv: line 3: threads 'x'"},
      {header + "rays,a,b,1,2,3,4,5,rays,0.5s,0.5,0,0,,0,0,0\n",
       "p.csv: line 2: wall_seconds '0.5s'"},
      {header + "rays,a,b,1,2,3,-4,5,rays,0.5,0.5,0,0,,0,0,0\n", "p.csv: line 2: steps '-4'"},
      {header + "speed,a,b,1,2,3,4,5,rays,0.5,0.5,0,0,,0,0,0\n",
       "p.csv: line 2: unknown kind 'speed'"},
      {header + "rays,a,b,1,2,3,4,5,rays,0.5,0.5,0,x,,0,0,0\n", "p.csv: line 2: deposits 'x'"},
      {header + "scale,a,b,1,2,3,4,5,rays,0.5,0.5,0,0,,y,0,0\n",
       "p.csv: line 2: stored_triangles 'y'"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf([&] { parsePerformanceCsv(c.text, "p.csv"); });
    EXPECT_EQ(e.rfind(c.expected, 0), 0u) << e;
  }
}

TEST(PerformanceCsv, SplitsQuotedFields) {
  EXPECT_EQ(splitCsvRecord("a,\"b,c\",\"d\"\"e\",,"),
            (std::vector<std::string>{"a", "b,c", "d\"e", "", ""}));
  EXPECT_EQ(splitCsvRecord(""), std::vector<std::string>{""});
}

}  // namespace
}  // namespace quartet
