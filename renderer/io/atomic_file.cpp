#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace quartet {
namespace {

[[noreturn]] void throwWithErrno(const std::filesystem::path& path, std::string_view problem,
                                 int error) {
  throw std::runtime_error(path.string() + ": " + std::string(problem) + ": " +
                           std::generic_category().message(error));
}

[[noreturn]] void throwAlreadyExists(const std::filesystem::path& path) {
  throw std::runtime_error(path.string() + ": already exists (use --overwrite)");
}

// Names are unique across processes (pid), threads and calls (counter), and unpredictable across
// reboots that recycle pids (random salt); O_EXCL makes any remaining collision a retry, not a
// clobber. The leading dot keeps half-written files out of casual directory listings.
std::filesystem::path temporaryPathBeside(const std::filesystem::path& destination,
                                          unsigned attempt) {
  static const unsigned long long salt = std::random_device{}();
  static std::atomic<unsigned long long> counter{0};
  char suffix[96];
  std::snprintf(suffix, sizeof suffix, ".%ld.%llx.%llu.%u.tmp", static_cast<long>(::getpid()), salt,
                counter.fetch_add(1), attempt);
  // Appended piecewise: `"." + string` trips a false -Wrestrict in g++ 12's inlined memcpy.
  std::string name(".");
  name += destination.filename().string();
  name += suffix;
  return destination.has_parent_path() ? destination.parent_path() / name
                                       : std::filesystem::path(name);
}

void removeQuietly(const std::filesystem::path& path) {
  ::unlink(path.c_str());
}

// Makes a completed rename durable across power loss; the rename itself already happened, so a
// failure here is not reported as a failed write.
void syncParentDirectory(const std::filesystem::path& destination) {
  std::filesystem::path directory =
      destination.has_parent_path() ? destination.parent_path() : std::filesystem::path(".");
  int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void writeAll(int fd, std::span<const std::byte> data, const std::filesystem::path& destination) {
  while (!data.empty()) {
    ssize_t written = ::write(fd, data.data(), data.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throwWithErrno(destination, "cannot write", errno);
    }
    data = data.subspan(static_cast<std::size_t>(written));
  }
}

}  // namespace

void requireWritableDestination(const std::filesystem::path& destination, Overwrite mode) {
  if (mode == Overwrite::Yes) return;
  std::error_code error;
  // symlink_status: a dangling symlink is an existing name, and link() would refuse it too.
  if (std::filesystem::exists(std::filesystem::symlink_status(destination, error))) {
    throwAlreadyExists(destination);
  }
}

StagedFile::StagedFile(const std::filesystem::path& destination, std::span<const std::byte> data)
    : destination_(destination) {
  int fd = -1;
  for (unsigned attempt = 0; fd < 0; ++attempt) {
    temporary_ = temporaryPathBeside(destination, attempt);
    fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt == 16)) {
      int error = errno;
      temporary_.clear();
      throwWithErrno(destination, "cannot create temporary file", error);
    }
  }
  try {
    writeAll(fd, data, destination);
    if (::fsync(fd) != 0) throwWithErrno(destination, "cannot flush to disk", errno);
  } catch (...) {
    ::close(fd);
    removeQuietly(temporary_);
    temporary_.clear();
    throw;
  }
  // Delayed write errors (quota, NFS) surface at close.
  if (::close(fd) != 0) {
    int error = errno;
    removeQuietly(temporary_);
    temporary_.clear();
    throwWithErrno(destination, "cannot write", error);
  }
}

StagedFile::StagedFile(StagedFile&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::exchange(other.temporary_, {})) {}

StagedFile::~StagedFile() {
  if (!temporary_.empty()) removeQuietly(temporary_);
}

void StagedFile::commit(Overwrite mode) {
  if (temporary_.empty()) {
    throw std::logic_error(destination_.string() + ": staged file committed twice");
  }
  const std::filesystem::path temporary = std::exchange(temporary_, {});
  auto fail = [&](std::string_view problem, int error) {
    removeQuietly(temporary);
    if (error == EEXIST) throwAlreadyExists(destination_);
    throwWithErrno(destination_, problem, error);
  };
  if (mode == Overwrite::Yes) {
    if (::rename(temporary.c_str(), destination_.c_str()) != 0)
      fail("cannot rename into place", errno);
  } else if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, destination_.c_str(),
                         RENAME_NOREPLACE) != 0) {
    // File systems without RENAME_NOREPLACE report EINVAL; link() refuses an existing name just
    // as atomically, at the cost of a second step to drop the temporary name.
    if (errno != EINVAL && errno != ENOSYS) fail("cannot rename into place", errno);
    if (::link(temporary.c_str(), destination_.c_str()) != 0) fail("cannot link into place", errno);
    removeQuietly(temporary);
  }
  syncParentDirectory(destination_);
}

void writeFileAtomically(const std::filesystem::path& destination, std::span<const std::byte> data,
                         Overwrite mode) {
  requireWritableDestination(destination, mode);
  StagedFile(destination, data).commit(mode);
}

void writeFileAtomically(const std::filesystem::path& destination, std::string_view data,
                         Overwrite mode) {
  writeFileAtomically(destination, std::as_bytes(std::span(data.data(), data.size())), mode);
}

}  // namespace quartet
