#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "fault_folders.h"
#include "scratch_dir.h"

namespace quartet {
namespace {

using test::readFileText;
using test::ScratchDir;
using test::writeFileText;

// Runs `action`, expecting std::runtime_error, and returns its message.
template <typename Action>
std::string errorMessageOf(Action action) {
  try {
    action();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  ADD_FAILURE() << "no std::runtime_error thrown";
  return {};
}

TEST(AtomicFile, WritesExactBytesAndLeavesNoTemporary) {
  ScratchDir dir;
  std::string content("binary\0with\nzeros\xff", 18);
  writeFileAtomically(dir / "out.bin", content, Overwrite::No);
  EXPECT_EQ(readFileText(dir / "out.bin"), content);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.bin"}));
}

TEST(AtomicFile, WritesEmptyFile) {
  ScratchDir dir;
  writeFileAtomically(dir / "empty", std::string_view(), Overwrite::No);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "empty"));
  EXPECT_EQ(std::filesystem::file_size(dir / "empty"), 0u);
}

TEST(AtomicFile, OverwriteNoRefusesAndKeepsOldContent) {
  ScratchDir dir;
  writeFileText(dir / "out.txt", "old");
  std::string message =
      errorMessageOf([&] { writeFileAtomically(dir / "out.txt", "new", Overwrite::No); });
  EXPECT_EQ(message, (dir / "out.txt").string() + ": already exists (use --overwrite)");
  EXPECT_EQ(readFileText(dir / "out.txt"), "old");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, OverwriteNoRefusesAtCommitTimeToo) {
  // The destination appears after staging: the rename itself must refuse, not just the check.
  ScratchDir dir;
  StagedFile staged(dir / "out.txt", std::as_bytes(std::span("new", 3)));
  writeFileText(dir / "out.txt", "raced");
  std::string message = errorMessageOf([&] { staged.commit(Overwrite::No); });
  EXPECT_NE(message.find("already exists"), std::string::npos) << message;
  EXPECT_EQ(readFileText(dir / "out.txt"), "raced");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, OverwriteYesReplaces) {
  ScratchDir dir;
  writeFileText(dir / "out.txt", "old content that is longer");
  writeFileAtomically(dir / "out.txt", "new", Overwrite::Yes);
  EXPECT_EQ(readFileText(dir / "out.txt"), "new");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, UncommittedStagedFileLeavesNothing) {
  ScratchDir dir;
  {
    StagedFile staged(dir / "out.txt", std::as_bytes(std::span("abc", 3)));
    EXPECT_EQ(dir.listing().size(), 1u);  // the temporary exists while staged
    EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
  }
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFile, ConcurrentWritersWithOverwriteNoHaveExactlyOneWinner) {
  ScratchDir dir;
  constexpr int kWriters = 8;
  std::atomic<int> successes{0};
  std::atomic<int> winner{-1};
  std::vector<std::thread> threads;
  for (int i = 0; i < kWriters; ++i) {
    threads.emplace_back([&, i] {
      std::string content = "writer " + std::to_string(i) + std::string(100000, 'x');
      try {
        writeFileAtomically(dir / "out.txt", content, Overwrite::No);
        successes++;
        winner = i;
      } catch (const std::runtime_error&) {
      }
    });
  }
  for (auto& thread : threads) thread.join();
  ASSERT_EQ(successes.load(), 1);
  EXPECT_EQ(readFileText(dir / "out.txt"),
            "writer " + std::to_string(winner.load()) + std::string(100000, 'x'));
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"out.txt"}));
}

TEST(AtomicFile, MissingDirectoryGivesOneLineErrorNamingPath) {
  ScratchDir dir;
  auto destination = dir / "no/such/dir/out.txt";
  std::string message =
      errorMessageOf([&] { writeFileAtomically(destination, "x", Overwrite::No); });
  EXPECT_EQ(message.rfind(destination.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFile, FileInPlaceOfDirectoryGivesOneLineError) {
  // Works for root too, unlike permission bits: no file can be created below a regular file.
  ScratchDir dir;
  writeFileText(dir / "notadir", "I am a file");
  auto destination = dir / "notadir" / "out.txt";
  std::string message =
      errorMessageOf([&] { writeFileAtomically(destination, "x", Overwrite::Yes); });
  EXPECT_EQ(message.rfind(destination.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("Not a directory"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"notadir"}));
  EXPECT_EQ(readFileText(dir / "notadir"), "I am a file");
}

// Entries of dir whose name holds name: a finished file or a leftover temporary of it.
std::set<std::string> entriesNaming(const std::filesystem::path& dir, const std::string& name) {
  std::set<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (file.find(name) != std::string::npos) found.insert(file);
  }
  return found;
}

TEST(AtomicFile, ReadOnlyDirectoryGivesOneLineErrorAndNoTemporary) {
  // A read-only mount as root (CI), permission bits otherwise (fault_folders.h).
  ScratchDir dir;
  test::ReadOnlyFolder ro(dir.path());
  if (!ro.usable()) GTEST_SKIP() << "no folder refuses writes here: " << ro.whyNot();
  auto destination = ro.path() / "quartet-atomic-out.txt";
  std::string message =
      errorMessageOf([&] { writeFileAtomically(destination, "x", Overwrite::No); });
  EXPECT_EQ(message.rfind(destination.string() + ": cannot create temporary file: ", 0), 0u)
      << ro.how() << ": " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_TRUE(entriesNaming(ro.path(), "quartet-atomic-out").empty()) << ro.how();
}

TEST(AtomicFile, FullFileSystemGivesOneLineErrorAndNoTemporary) {
  ScratchDir dir;
  std::string message;
  std::filesystem::path destination;
  {
    test::FullFolder full(dir.path());
    destination = full.path() / "out.bin";
    message = errorMessageOf(
        [&] { writeFileAtomically(destination, std::string(100000, 'z'), Overwrite::No); });
    EXPECT_NE(message.find(full.expectedError()), std::string::npos)
        << full.how() << ": " << message;
    EXPECT_TRUE(entriesNaming(full.path(), "out.bin").empty()) << full.how();
  }
  EXPECT_EQ(message.rfind(destination.string() + ": cannot ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(AtomicFile, FailedWriteMidwayRemovesTemporary) {
  // A file-size limit makes write() fail with EFBIG part way, standing in for a full disk.
  // SIGXFSZ is ignored so the failure arrives as an error code instead of killing the process.
  ScratchDir dir;
  rlimit previous{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &previous), 0);
  auto previousHandler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = previous;
  limited.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string message = errorMessageOf(
      [&] { writeFileAtomically(dir / "big.bin", std::string(100000, 'z'), Overwrite::No); });
  ::setrlimit(RLIMIT_FSIZE, &previous);
  ::signal(SIGXFSZ, previousHandler);
  EXPECT_EQ(message.rfind((dir / "big.bin").string() + ": cannot write: ", 0), 0u) << message;
  EXPECT_TRUE(dir.listing().empty());
}

TEST(AtomicFile, RelativePathWithoutDirectoryPart) {
  ScratchDir dir;
  auto previous = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  writeFileAtomically("plain.txt", "here", Overwrite::No);
  std::filesystem::current_path(previous);
  EXPECT_EQ(readFileText(dir / "plain.txt"), "here");
  EXPECT_EQ(dir.listing(), (std::set<std::string>{"plain.txt"}));
}

}  // namespace
}  // namespace quartet
