#pragma once
// Snapshots on their own thread (so Ctrl+S writes within a second whatever the render
// thread is doing: a 4K camera pass, the radius probe, a long light pass). A request carries
// what the render thread would otherwise be asked for (display settings, scene warnings, folder);
// the writer takes the latest published frame when it gets to the request, i.e. what is on
// screen, and writes EXR, PNG and JSON atomically without overwriting (io/output_set.h).
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/output_set.h"
#include "session/frame_exchange.h"
#include "session/session_log.h"
#include "session/session_settings.h"

namespace quartet {

enum class SnapshotKind : uint8_t { Manual, Autosave };

struct SnapshotRequest {
  SnapshotKind kind = SnapshotKind::Manual;
  std::filesystem::path folder;
  DisplaySettings display;  // as the user last set it (exposure and curve of the PNG)
  std::vector<std::string> warnings;
  bool paused = false;
};

class SnapshotWriter {
 public:
  SnapshotWriter(const FrameExchange& frames, SessionLog* log);
  // Writes what is still queued, then joins.
  ~SnapshotWriter();
  SnapshotWriter(const SnapshotWriter&) = delete;
  SnapshotWriter& operator=(const SnapshotWriter&) = delete;

  void request(SnapshotRequest r);
  // Blocks until every request made so far is written (or has failed).
  void waitIdle();
  uint64_t written() const;
  OutputSet last() const;

 private:
  void run();
  void write(const SnapshotRequest& r);

  const FrameExchange& frames_;
  SessionLog* log_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<SnapshotRequest> queue_;
  bool busy_ = false, stop_ = false;
  uint64_t written_ = 0;
  OutputSet last_;
  std::thread thread_;  // last: starts once everything above is constructed
};

// The prefix of a snapshot: FOLDER/SCENE-METHOD-YYYYMMDD-HHMMSS-iN, with -2, -3, ... appended
// when files of that name exist already.
std::filesystem::path snapshotPrefix(const std::filesystem::path& folder,
                                     const std::string& scenePath, const std::string& method,
                                     uint64_t iterations);

}  // namespace quartet
