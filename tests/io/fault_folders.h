#pragma once
// Folders that refuse writes whoever runs the test. CI runs as root, for whom permission bits
// mean nothing, so a chmod alone would test nothing there; each folder tries the mechanisms in
// order and says which one it used.
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace quartet::test {

// True when no file can be created in dir (the probe is removed if it could).
inline bool refusesNewFiles(const std::filesystem::path& dir) {
  const std::filesystem::path probe = dir / ".quartet-write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return true;
  ::close(fd);
  ::unlink(probe.c_str());
  return false;
}

// A folder in which no file can be created:
// 1. a read-only tmpfs mounted on DIR/ro (EROFS; needs CAP_SYS_ADMIN, which root has on CI);
// 2. else, for a user other than root, DIR/ro with mode r-x (EACCES);
// 3. else /sys, whose sysfs refuses new files even to root (EACCES, or EROFS where mounted ro).
// usable() is false, with whyNot() saying what was tried, only when none of them works.
class ReadOnlyFolder {
 public:
  explicit ReadOnlyFolder(const std::filesystem::path& scratch) : owned_(scratch / "ro") {
    std::filesystem::create_directories(owned_);
    if (::mount("quartet-ro", owned_.c_str(), "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV,
                "size=4k") == 0) {
      if (accept(owned_, "read-only tmpfs")) {
        mounted_ = true;
        return;
      }
      ::umount2(owned_.c_str(), MNT_DETACH);
      whyNot_ = "read-only tmpfs: accepts new files";
    } else {
      whyNot_ = std::string("mount(tmpfs, ro): ") + std::strerror(errno);
    }
    std::filesystem::permissions(
        owned_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    chmodded_ = true;
    if (accept(owned_, "mode r-x")) return;
    whyNot_ += "; mode r-x: bypassed (root)";
    if (accept("/sys", "/sys (sysfs)")) return;
    whyNot_ += "; /sys: accepts new files";
    path_.clear();
  }
  ~ReadOnlyFolder() {
    if (mounted_) ::umount2(owned_.c_str(), MNT_DETACH);
    std::error_code ignored;
    if (chmodded_) std::filesystem::permissions(owned_, std::filesystem::perms::owner_all, ignored);
  }
  ReadOnlyFolder(const ReadOnlyFolder&) = delete;
  ReadOnlyFolder& operator=(const ReadOnlyFolder&) = delete;

  bool usable() const { return !path_.empty(); }
  const std::filesystem::path& path() const { return path_; }
  const std::string& how() const { return how_; }
  const std::string& whyNot() const { return whyNot_; }

 private:
  bool accept(const std::filesystem::path& dir, const char* how) {
    if (!refusesNewFiles(dir)) return false;
    path_ = dir;
    how_ = how;
    return true;
  }

  std::filesystem::path owned_, path_;
  std::string how_, whyNot_;
  bool mounted_ = false, chmodded_ = false;
};

// A folder on a file system with no room left: a 64 KiB tmpfs mounted on DIR/full and filled
// to the last byte (ENOSPC; needs CAP_SYS_ADMIN). Elsewhere a file-size limit for this process
// (RLIMIT_FSIZE, SIGXFSZ ignored so the failure is an error code, not a kill) makes any write
// past kLimitBytes fail with EFBIG, the same path through the code as a full disk. Always usable;
// how() says which it is.
class FullFolder {
 public:
  static constexpr rlim_t kLimitBytes = 64;

  explicit FullFolder(const std::filesystem::path& scratch) : path_(scratch / "full") {
    std::filesystem::create_directories(path_);
    if (::mount("quartet-full", path_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, "size=64k") == 0) {
      mounted_ = true;
      fill();
      how_ = "full 64 KiB tmpfs";
      return;
    }
    how_ = std::string("file-size limit (mount: ") + std::strerror(errno) + ")";
    ::getrlimit(RLIMIT_FSIZE, &previousLimit_);
    previousHandler_ = ::signal(SIGXFSZ, SIG_IGN);
    rlimit limited = previousLimit_;
    limited.rlim_cur = kLimitBytes;
    limited_ = ::setrlimit(RLIMIT_FSIZE, &limited) == 0;
  }
  ~FullFolder() {
    if (mounted_) ::umount2(path_.c_str(), MNT_DETACH);
    if (limited_) ::setrlimit(RLIMIT_FSIZE, &previousLimit_);
    if (previousHandler_ != SIG_ERR) ::signal(SIGXFSZ, previousHandler_);
  }
  FullFolder(const FullFolder&) = delete;
  FullFolder& operator=(const FullFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::string& how() const { return how_; }
  // The error text a write into the folder gives.
  const char* expectedError() const {
    return mounted_ ? "No space left on device" : "File too large";
  }

 private:
  static constexpr const char* kFiller = "filler";

  // Writes until the file system refuses, so the next file's first data block has nowhere to go.
  void fill() {
    const int fd =
        ::open((path_ / kFiller).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return;
    char block[4096];
    std::memset(block, 'f', sizeof block);
    while (::write(fd, block, sizeof block) > 0) {
    }
    ::close(fd);
  }

  std::filesystem::path path_;
  std::string how_;
  bool mounted_ = false, limited_ = false;
  rlimit previousLimit_{};
  void (*previousHandler_)(int) = SIG_ERR;
};

}  // namespace quartet::test
