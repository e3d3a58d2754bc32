#include "session/snapshot_writer.h"

#include "session/setting_table.h"

#include <ctime>

#include "scene/light.h"
#include "session/stats_snapshot.h"

namespace quartet {

SnapshotWriter::SnapshotWriter(const FrameExchange& frames, SessionLog* log)
    : frames_(frames), log_(log), thread_([this] { run(); }) {}

SnapshotWriter::~SnapshotWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void SnapshotWriter::request(SnapshotRequest r) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(r));
  }
  wake_.notify_one();
}

void SnapshotWriter::waitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return queue_.empty() && !busy_; });
}

uint64_t SnapshotWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

OutputSet SnapshotWriter::last() const {
  std::lock_guard lock(mutex_);
  return last_;
}

void SnapshotWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stop_ with nothing left
    SnapshotRequest r = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    write(r);
    lock.lock();
    busy_ = false;
    if (queue_.empty()) idle_.notify_all();
  }
}

void SnapshotWriter::write(const SnapshotRequest& r) {
  const std::shared_ptr<const SessionFrame> frame = frames_.latest();
  if (!frame) {
    log_->warning("nothing to save yet: no iteration has finished");
    return;
  }
  const StatsSnapshot& s = frame->stats;
  try {
    const auto prefix =
        snapshotPrefix(r.folder, s.settings.scenePath, s.settings.method, s.iterations);
    nlohmann::json j;
    j["quartet"] = "0.1";
    j["scene"] = s.settings.scenePath;
    j["camera"] = s.cameraName;
    // The view itself: after mouse moves the named glTF camera no longer says where it was.
    const Camera& v = s.view;
    j["view"] = {{"position", {v.position.x, v.position.y, v.position.z}},
                 {"forward", {v.forward.x, v.forward.y, v.forward.z}},
                 {"up", {v.up.x, v.up.y, v.up.z}},
                 {"yfovRadians", v.yfov}};
    j["effects"] = s.effects;
    j["lightUnits"] = kLightUnitsNote;
    j["warnings"] = r.warnings;
    j["settings"] = settingsJson(s.settings);
    j["stats"] = statsJson(s);
    j["viewer"] = {{"snapshot", r.kind == SnapshotKind::Manual ? "manual" : "autosave"},
                   {"display", displayJson(r.display)},
                   {"paused", r.paused},
                   {"reference", s.referencePath}};
    j["viewer"].update(viewerSettingsJson(s.settings));
    j["timings"] = {{"renderSeconds", s.elapsedSeconds}};
    const OutputSet out = writeOutputs(prefix, frame->image, j, r.display.exposureStops,
                                       Overwrite::No, r.display.curve);
    {
      std::lock_guard lock(mutex_);
      last_ = out;
      ++written_;
    }
    log_->info(std::string(r.kind == SnapshotKind::Manual ? "snapshot" : "autosave") +
               " written: " + out.exr.string() + ", " + out.png.string() + ", " +
               out.json.string());
  } catch (const std::exception& e) {
    log_->error(std::string("snapshot failed: ") + e.what());
  }
}

std::filesystem::path snapshotPrefix(const std::filesystem::path& folder,
                                     const std::string& scenePath, const std::string& method,
                                     uint64_t iterations) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  const std::string base = std::filesystem::path(scenePath).stem().string() + "-" + method + "-" +
                           stamp + "-i" + std::to_string(iterations);
  auto taken = [&](const std::string& name) {
    for (const char* ext : {".exr", ".png", ".json"})
      if (std::filesystem::exists(folder / (name + ext))) return true;
    return false;
  };
  std::string name = base;
  for (int k = 2; taken(name); ++k) name = base + "-" + std::to_string(k);
  return folder / name;
}

}  // namespace quartet
