#include "bench/bench_results.h"

#include <gtest/gtest.h>

#include <sstream>

namespace quartet {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(BenchCsv, EscapesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvEscape("cornell-box"), "cornell-box");
  EXPECT_EQ(csvEscape("a,b"), "\"a,b\"");
  EXPECT_EQ(csvEscape("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvEscape("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvEscape(""), "");
}

TEST(BenchCsv, HeaderAndOneLinePerRow) {
  BenchRow a{"cornell-box", "sppm", 1, 0, 0.5, 0.75, 10, 1000, {}, {}, {}};
  a.whole.relMse = 0.25;
  a.whole.rmse = 0.5;
  a.whole.mape = 0.125;
  a.whole.relMseFine = 1.5;
  a.whole.relMseByQuintile = {1, 2, 3, 4, 5};
  BenchRow b = a;
  b.scene = "odd,name";
  b.checkpoint = 1;
  b.hard = ErrorMetrics{};
  b.hard->relMse = 2.0;
  b.hard->pixels = 7;
  const std::vector<std::string> l = lines(formatResultsCsv({a, b}));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0], kResultsCsvHeader);
  EXPECT_EQ(
      l[0],
      "scene,method,seed,checkpoint,seconds,cpu_seconds,iterations,light_paths,relmse,rmse,mape,"
      "hard_relmse,hard_rmse,hard_mape,hard_pixels,relmse_eps1e-3,relmse_q1,relmse_q2,relmse_q3,"
      "relmse_q4,relmse_q5,indirect_relmse,indirect_relmse_eps1e-3");
  EXPECT_EQ(l[1], "cornell-box,sppm,1,0,0.5,0.75,10,1000,0.25,0.5,0.125,,,,,1.5,1,2,3,4,5,,");
  EXPECT_EQ(l[2], "\"odd,name\",sppm,1,1,0.5,0.75,10,1000,0.25,0.5,0.125,2,0,0,7,1.5,1,2,3,4,5,,");
}

TEST(BenchCsv, EmptyResultsAreJustTheHeader) {
  EXPECT_EQ(formatResultsCsv({}), std::string(kResultsCsvHeader) + "\n");
}

}  // namespace
}  // namespace quartet
