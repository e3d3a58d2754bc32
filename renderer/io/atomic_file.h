#pragma once
// Crash-safe file output: a destination either keeps its old content or holds the complete new
// content, never a torn write, and a failed write leaves no temporary file behind.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace quartet {

enum class Overwrite { No, Yes };

// Throws std::runtime_error("PATH: already exists (use --overwrite)") when mode is No and the
// destination exists. A check only: writeFileAtomically repeats it atomically at commit.
void requireWritableDestination(const std::filesystem::path& destination, Overwrite mode);

// The complete content of a future file, written and fsynced to a uniquely named temporary file
// in the destination's directory, so that commit() is a single rename on the same file system.
// Destroying an uncommitted StagedFile removes the temporary file.
class StagedFile {
 public:
  StagedFile(const std::filesystem::path& destination, std::span<const std::byte> data);
  StagedFile(StagedFile&& other) noexcept;
  StagedFile& operator=(StagedFile&&) = delete;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();

  // Moves the staged content into place. With Overwrite::No an existing destination is never
  // replaced, even one created after requireWritableDestination was called.
  void commit(Overwrite mode);

  const std::filesystem::path& destination() const { return destination_; }

 private:
  std::filesystem::path destination_;
  std::filesystem::path temporary_;  // empty once committed or moved from
};

// Throws std::runtime_error with one line "PATH: problem: strerror" on any failure.
void writeFileAtomically(const std::filesystem::path& destination, std::span<const std::byte> data,
                         Overwrite mode);
void writeFileAtomically(const std::filesystem::path& destination, std::string_view data,
                         Overwrite mode);

}  // namespace quartet
