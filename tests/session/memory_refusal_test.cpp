// An image size this machine cannot hold is refused before the render thread allocates it: at
// start (the viewer's validateSessionSettings call) and as a Settings-panel edit, where the
// render keeps its old size and goes on. 16384² for a photon method needs some 300 GB
// (integrator/render_memory.cpp), beyond any machine CI runs on.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "integrator/render_memory.h"
#include "session/render_session.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using test::tinySettings;

TEST(MemoryRefusal, ImpossibleSizeIsRefusedInOneLine) {
  SessionSettings s = tinySettings("fourchain");
  s.photon.width = s.photon.height = 16384;
  const std::string problem = validateSessionSettings(s);
  EXPECT_EQ(problem.rfind("image 16384x16384 (fourchain, 1 thread) needs about ", 0), 0u)
      << problem;
  EXPECT_NE(problem.find(" GB of memory, more than the "), std::string::npos) << problem;
  EXPECT_EQ(problem.find('\n'), std::string::npos);
  EXPECT_TRUE(validateSessionSettings(tinySettings("fourchain")).empty());
}

TEST(MemoryRefusal, EstimateGrowsWithPixelsWorkersAndTheSession) {
  RenderFootprint small{false, 256, 256, 1, false}, large{false, 512, 512, 1, false};
  RenderFootprint workers = small, session = small, pt = small;
  workers.threads = 4;
  session.session = true;
  pt.pathTracer = true;
  EXPECT_GT(estimatePeakBytes(large), estimatePeakBytes(small));
  EXPECT_GT(estimatePeakBytes(workers), estimatePeakBytes(small));
  EXPECT_GT(estimatePeakBytes(session), estimatePeakBytes(small));
  EXPECT_LT(estimatePeakBytes(pt), estimatePeakBytes(small)) << "the path tracer keeps one film";
  EXPECT_GT(usableMemoryBytes(), 0.0);
}

TEST(MemoryRefusal, ResolutionEditBeyondMemoryIsRefusedAndRenderingContinues) {
  SessionLog log(false);
  RenderSession session(tinySettings("sppm"), {}, &log);
  ASSERT_TRUE(session.runOnce());
  session.post(makeEdit(EditTier::Scene, "resolution", [](SessionSettings& s, DisplaySettings&) {
    s.photon.width = s.photon.height = 16384;
  }));
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.settings().photon.width, 24);
  const auto frame = session.frames().latest();
  EXPECT_EQ(frame->image.width, 24);
  EXPECT_EQ(frame->stats.iterations, 2u) << "a refused edit resets nothing";
  std::vector<LogLine> lines;
  log.linesAfter(0, &lines);
  bool refused = false;
  for (const LogLine& l : lines)
    refused = refused || (l.text.find("edit 'resolution' refused: image 16384x16384") == 0 &&
                          l.text.find("of memory") != std::string::npos);
  EXPECT_TRUE(refused);
}

}  // namespace
}  // namespace quartet
