#pragma once
// The RenderSession (architecture.md "Threads", "Edit tiers"): owns the scene, its BVH, the
// camera and the current integrator; runs one iteration at a time on the render thread; drains
// an edit queue between iterations, applying each edit in its tier; publishes an immutable
// SessionFrame after every iteration. Everything marked "any thread" is safe to call from the
// GUI while the render thread runs; the rest belongs to the render thread (or a test driving
// the session without one).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "integrator/progressive_integrator.h"
#include "io/output_set.h"
#include "scene/embree_bvh.h"
#include "scene/scene.h"
#include "session/camera_control.h"
#include "session/frame_exchange.h"
#include "session/session_log.h"
#include "session/session_settings.h"
#include "session/snapshot_writer.h"
#include "session/stats_snapshot.h"

namespace quartet {

struct CameraMove {
  enum class Kind : uint8_t { Orbit, Pan, Dolly };
  Kind kind = Kind::Orbit;
  float a = 0.f, b = 0.f;  // orbit: yaw, pitch (radians); pan: dx, dy (fractions); dolly: factor
};

struct SessionEdit {
  EditTier tier = EditTier::Display;
  std::string what;  // for the log; empty: not logged (camera drags)
  std::function<void(SessionSettings&, DisplaySettings&)> apply;  // may be empty
  std::optional<CameraMove> camera;                               // scene tier
  bool reloadScene = false;                                       // scene tier: read the file again
};

SessionEdit makeEdit(EditTier tier, std::string what,
                     std::function<void(SessionSettings&, DisplaySettings&)> apply);
SessionEdit makeCameraEdit(CameraMove move);

class RenderSession {
 public:
  RenderSession(SessionSettings settings, DisplaySettings display, SessionLog* log);
  ~RenderSession();
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  // Any thread.
  void post(SessionEdit edit);
  void setPaused(bool paused);
  bool paused() const { return paused_.load(); }
  void requestStep();  // one iteration, then paused
  // Written on the snapshot thread from the latest published frame (what is on screen), with
  // the display settings last posted, whatever the render thread is doing.
  void requestSnapshot();
  void requestReference(std::string path);  // "" unloads
  void requestStop();
  // The display's chain view (DisplaySettings::chainView): read by the render thread when it
  // publishes, so the next frame carries that chain's image; a paused session republishes its
  // latest frame with it.
  void setChainView(int view);
  FrameExchange& frames() { return frames_; }
  SessionLog& log() { return *log_; }
  uint64_t snapshotsWritten() const { return snapshots_.written(); }
  // The settings in force, copied after every batch of edits is applied or refused, so a GUI
  // can show what the session kept instead of a refused value. The version rises with each
  // copy; editsPending() says whether posted edits are still queued (their outcome unknown).
  SessionSettings appliedSettings() const;
  uint64_t appliedSettingsVersion() const { return appliedVersion_.load(); }
  bool editsPending() const;

  // A scene load in progress, as its phases report (scene/load_progress.h): any thread.
  struct LoadStatus {
    bool loading = false;
    std::string scene, phase;
    double fraction = 0.0;  // of the whole load, BVH included
    double seconds = 0.0;   // since the load began
  };
  LoadStatus loadStatus() const;
  // Any thread: stops the load in progress within one piece of its work; the scene loaded
  // before it, if any, stays.
  void cancelLoad() { cancelLoad_.store(true); }

  // The render thread's loop, until requestStop().
  void run();
  // One turn of the loop: applies queued edits and requests, then runs one iteration unless
  // paused, the budget is reached or no scene is loaded. Returns whether it ran an iteration.
  bool runOnce();

  // Render thread (or a test without one).
  const SessionSettings& settings() const { return settings_; }
  const DisplaySettings& display() const { return display_; }
  const CameraRig& cameraRig() const { return rig_; }
  bool sceneLoaded() const { return scene_ != nullptr; }
  // The last snapshot's files (empty before the first). runOnce() returns only once the
  // snapshots requested before it are written.
  OutputSet lastSnapshot() const { return snapshots_.last(); }
  const std::array<uint64_t, kEditTierCount>& appliedEdits() const { return appliedEdits_; }
  uint64_t integratorGeneration() const { return integratorGeneration_; }
  uint64_t sceneGeneration() const { return sceneGeneration_; }

 private:
  struct Requests;
  void drainRequests();
  void applyEdits(std::vector<SessionEdit>& edits);
  bool loadScene(const SessionSettings& next);
  // A new environment for the loaded scene (settings' scene tier); false, logged, when refused.
  bool relight(const EnvironmentSettings& environment);
  bool buildIntegrator();
  bool iterate();
  std::shared_ptr<SessionFrame> makeFrame();
  void publish();
  void publishRunning(const IterationProgress& progress);
  bool resetsIntegrator(const SessionEdit& edit);
  void fillChainView(SessionFrame& frame) const;
  void republishChainView();
  void recordHistory(const Image& image);
  void checkBudget();
  uint64_t iterationsDone() const;  // of the current integrator; 0 without one
  SnapshotRequest snapshotRequest(SnapshotKind kind) const;  // mutex_ held
  void loadReference(const std::string& path);

  SessionLog* log_;
  SessionSettings settings_;
  DisplaySettings display_;

  // Render-thread state. Destruction order matters: the integrator holds references to the BVH
  // and scene, so it is declared after them.
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<EmbreeBvh> bvh_;
  CameraRig rig_;
  std::unique_ptr<ProgressiveIntegrator> integrator_;
  uint64_t integratorGeneration_ = 0, sceneGeneration_ = 0;
  std::array<uint64_t, kEditTierCount> appliedEdits_{};
  double elapsed_ = 0.0, lastIterationSeconds_ = 0.0;
  double lastAutosave_ = 0.0;
  StatsHistory history_;
  std::shared_ptr<const Image> reference_;
  std::string referencePath_;
  bool warnedNoVisiblePath_ = false;
  uint64_t droppedReported_ = 0;
  bool budgetReached_ = false;
  uint64_t sequence_ = 0;
  bool chainViewChanged_ = false;
  bool integratorStale_ = false;
  bool firstIterationLogged_ = false;  // an iteration was cancelled: rebuild before the next
  std::chrono::steady_clock::time_point loadStart_{};
  double firstImageSeconds_ = -1.0;  // < 0 until the scene's first frame

  // Shared with other threads.
  std::unique_ptr<Requests> requests_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> paused_{false};
  std::atomic<bool> stop_{false};
  // Set by requestStop and by posted edits that rebuild the integrator: the running iteration
  // stops within a few light-pass rounds instead of finishing (so Esc and camera drags
  // answer within a second whatever an iteration costs).
  std::atomic<bool> cancel_{false};
  std::atomic<bool> cancelLoad_{false};
  mutable std::mutex loadMutex_;  // guards load_ (reported from Embree's build threads too)
  LoadStatus load_;
  SessionSettings appliedSettings_;  // guarded by mutex_
  // Guarded by mutex_: the display as the posted edits leave it (a snapshot's PNG shows what the
  // user sees even while those edits wait for the iteration to end), the scene's warnings.
  DisplaySettings postedDisplay_;
  std::vector<std::string> postedWarnings_;
  std::atomic<uint64_t> appliedVersion_{0};
  std::atomic<int> chainView_{kEstimateView};
  FrameExchange frames_;
  SnapshotWriter snapshots_{frames_, log_};  // after frames_: its thread reads them
};

}  // namespace quartet
