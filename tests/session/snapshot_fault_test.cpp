// Snapshots and autosaves into a folder that refuses them (read-only, or a full file system):
// the session logs one error line naming the file and keeps rendering, and leaves nothing
// half-written behind. The folders come from tests/io/fault_folders.h, which works for root too.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../io/fault_folders.h"
#include "session/render_session.h"
#include "session_test_util.h"

namespace quartet {
namespace {

using test::tinySettings;

std::vector<std::string> errorLines(const SessionLog& log) {
  std::vector<LogLine> lines;
  log.linesAfter(0, &lines);
  std::vector<std::string> errors;
  for (const LogLine& l : lines)
    if (l.level == LogLevel::Error) errors.push_back(l.text);
  return errors;
}

// Names in dir that a snapshot of the Cornell box would have written (finished or temporary).
std::vector<std::string> snapshotLeftovers(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.find("cornell-box-") != std::string::npos) found.push_back(name);
  }
  return found;
}

// A manual snapshot and an autosave every iteration into folder: each fails with one logged
// line holding `expected`, and the render goes on iterating.
void expectSnapshotsFailAndRenderingContinues(const std::filesystem::path& folder,
                                              const std::string& expected, const std::string& how) {
  std::printf("fault folder: %s (%s)\n", folder.c_str(), how.c_str());  // for the CTest log
  SessionLog log(false);
  SessionSettings s = tinySettings("sppm");
  s.snapshotFolder = folder.string();
  s.autosaveIterations = 1;
  RenderSession session(s, {}, &log);
  ASSERT_TRUE(session.runOnce()) << how;  // loads, iterates, autosave fails
  session.requestSnapshot();
  ASSERT_TRUE(session.runOnce()) << how;  // manual snapshot fails, then iterates and autosaves
  ASSERT_TRUE(session.runOnce()) << how;
  EXPECT_EQ(session.frames().latest()->stats.iterations, 3u) << how;
  EXPECT_EQ(session.snapshotsWritten(), 0u) << how;
  const std::vector<std::string> errors = errorLines(log);
  EXPECT_EQ(errors.size(), 4u) << how << ": three autosaves and one snapshot";
  for (const std::string& e : errors) {
    EXPECT_EQ(e.rfind("snapshot failed: " + folder.string() + "/cornell-box-sppm-", 0), 0u)
        << how << ": " << e;
    EXPECT_NE(e.find(expected), std::string::npos) << how << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_TRUE(snapshotLeftovers(folder).empty()) << how;
}

TEST(SnapshotFaults, ReadOnlyFolderIsLoggedAndRenderingContinues) {
  const auto dir = test::freshTempDir("ro-snapshot");
  {
    test::ReadOnlyFolder ro(dir);
    if (!ro.usable()) GTEST_SKIP() << "no folder refuses writes here: " << ro.whyNot();
    expectSnapshotsFailAndRenderingContinues(ro.path(), "cannot create temporary file", ro.how());
  }
  std::filesystem::remove_all(dir);
}

TEST(SnapshotFaults, FullFolderIsLoggedAndRenderingContinues) {
  const auto dir = test::freshTempDir("full-snapshot");
  {
    test::FullFolder full(dir);
    expectSnapshotsFailAndRenderingContinues(full.path(), full.expectedError(), full.how());
  }
  std::filesystem::remove_all(dir);
}

TEST(SnapshotFaults, SnapshotSucceedsOnceTheFolderTakesWritesAgain) {
  // The failure leaves no state behind: the same session writes the next snapshot elsewhere.
  const auto dir = test::freshTempDir("recover-snapshot");
  SessionLog log(false);
  SessionSettings s = tinySettings("sppm");
  s.snapshotFolder = (dir / "not-a-folder" / "snapshots").string();
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "not-a-folder") << "a file where the folder should be"; }
  RenderSession session(s, {}, &log);
  ASSERT_TRUE(session.runOnce());
  session.requestSnapshot();
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.snapshotsWritten(), 0u);
  ASSERT_EQ(errorLines(log).size(), 1u);
  EXPECT_NE(errorLines(log)[0].find("cannot create directory"), std::string::npos)
      << errorLines(log)[0];
  std::filesystem::remove(dir / "not-a-folder");
  session.requestSnapshot();
  ASSERT_TRUE(session.runOnce());
  EXPECT_EQ(session.snapshotsWritten(), 1u);
  EXPECT_TRUE(std::filesystem::exists(session.lastSnapshot().json));
  EXPECT_EQ(session.frames().latest()->stats.iterations, 3u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quartet
