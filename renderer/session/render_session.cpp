#include "session/render_session.h"

#include "session/setting_table.h"

#include <chrono>
#include <cmath>
#include <ctime>

#include "integrator/render_memory.h"
#include "io/exr_io.h"
#include "metrics/error_metrics.h"
#include "scene/camera_select.h"
#include "scene/gltf_loader.h"
#include "scene/scene_error.h"

namespace quartet {
namespace {

// Seconds between running-estimate frames of a long iteration: the viewer then refreshes at
// least twice a second, at the cost of the workers idling at each piece's end.
constexpr double kRunningFramePeriod = 0.3;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double rate(uint64_t accepts, uint64_t attempts) {
  return attempts ? static_cast<double>(accepts) / static_cast<double>(attempts) : 0.0;
}

template <typename T>
void thinByTwo(std::vector<T>& v) {
  size_t kept = 0;
  for (size_t i = 0; i < v.size(); i += 2) v[kept++] = v[i];
  v.resize(kept);
}

}  // namespace

struct RenderSession::Requests {
  std::vector<SessionEdit> edits;
  bool step = false;
  std::optional<std::string> reference;
  bool chainView = false;  // the chain view changed
  bool any() const { return !edits.empty() || step || reference.has_value() || chainView; }
};

SessionEdit makeEdit(EditTier tier, std::string what,
                     std::function<void(SessionSettings&, DisplaySettings&)> apply) {
  SessionEdit e;
  e.tier = tier;
  e.what = std::move(what);
  e.apply = std::move(apply);
  return e;
}

SessionEdit makeCameraEdit(CameraMove move) {
  SessionEdit e;
  e.tier = EditTier::Scene;
  e.camera = move;
  return e;
}

std::string validateSessionSettings(const SessionSettings& s) {
  if (s.scenePath.empty()) return "no scene given";
  if (std::string problem = validateEnvironmentSettings(s.environment); !problem.empty())
    return problem;
  // Each setting's own range (session/setting_table.h), then what relates settings.
  for (const SettingSpec& spec : settingTable()) {
    if (spec.scope == SettingScope::Photon && s.pathTracer()) continue;
    if (std::string problem = checkSettingRange(spec, s); !problem.empty()) return problem;
  }
  const PhotonSettings& p = s.photon;
  // Refused in one line before the render thread allocates it, not by std::bad_alloc.
  if (std::string problem =
          checkRenderMemory({s.pathTracer(), p.width, p.height, p.threads, true}, s.method);
      !problem.empty())
    return problem;
  if (!s.pathTracer()) {
    if (!(p.minMutation <= p.maxMutation))
      return "mutation min (--mutation-min) must not exceed mutation max (--mutation-max)";
    if (!(p.initialMutation >= p.minMutation && p.initialMutation <= p.maxMutation))
      return "initial mutation (--mutation-initial) must lie within the mutation bounds";
    // The integrator's own checks: the table's ranges are meant to agree with them (a test
    // holds both at every range's ends).
    return validatePhotonSettings(p);
  }
  return {};
}

RenderSession::RenderSession(SessionSettings settings, DisplaySettings display, SessionLog* log)
    : log_(log),
      settings_(std::move(settings)),
      display_(display),
      requests_(std::make_unique<Requests>()),
      chainView_(display.chainView) {
  appliedSettings_ = settings_;
  postedDisplay_ = display_;
  // The first runOnce() loads the scene as a scene-tier edit, on the render thread, so the
  // window opens at once.
  SessionEdit load;
  load.tier = EditTier::Scene;
  load.reloadScene = true;
  requests_->edits.push_back(std::move(load));
}

RenderSession::~RenderSession() = default;

void RenderSession::post(SessionEdit edit) {
  {
    std::lock_guard lock(mutex_);
    if (resetsIntegrator(edit)) cancel_.store(true);
    requests_->edits.push_back(std::move(edit));
  }
  wake_.notify_one();
}

// Judged on the last applied settings, with mutex_ held: an edit that will be applied moves
// postedDisplay_ at once; estimator and scene edits rebuild the integrator (applyEdits), so the
// iteration in flight is wasted work and is cancelled, unless the edit will be refused.
bool RenderSession::resetsIntegrator(const SessionEdit& edit) {
  // Camera moves and resets change no setting: nothing to validate (validation reads the
  // cgroup's memory limit, I/O the GUI thread should not do per mouse move under mutex_).
  if (!edit.apply) return edit.tier >= EditTier::Estimator;
  SessionSettings trial = appliedSettings_;
  DisplaySettings display = postedDisplay_;
  if (edit.apply) edit.apply(trial, display);
  if (!validateSessionSettings(trial).empty()) return false;
  postedDisplay_ = display;
  return edit.tier >= EditTier::Estimator;
}

SessionSettings RenderSession::appliedSettings() const {
  std::lock_guard lock(mutex_);
  return appliedSettings_;
}

bool RenderSession::editsPending() const {
  std::lock_guard lock(mutex_);
  return !requests_->edits.empty();
}

void RenderSession::setPaused(bool paused) {
  if (paused_.exchange(paused) != paused) log_->info(paused ? "paused" : "resumed");
  wake_.notify_one();
}

void RenderSession::requestStep() {
  {
    std::lock_guard lock(mutex_);
    requests_->step = true;
  }
  paused_.store(true);
  wake_.notify_one();
}

void RenderSession::requestSnapshot() {
  std::lock_guard lock(mutex_);
  snapshots_.request(snapshotRequest(SnapshotKind::Manual));
}

SnapshotRequest RenderSession::snapshotRequest(SnapshotKind kind) const {
  SnapshotRequest r;
  r.kind = kind;
  r.folder = appliedSettings_.snapshotFolder;
  r.display = postedDisplay_;
  r.warnings = postedWarnings_;
  r.paused = paused_.load();
  return r;
}

void RenderSession::requestReference(std::string path) {
  {
    std::lock_guard lock(mutex_);
    requests_->reference = std::move(path);
  }
  wake_.notify_one();
}

RenderSession::LoadStatus RenderSession::loadStatus() const {
  std::lock_guard lock(loadMutex_);
  return load_;
}

void RenderSession::requestStop() {
  stop_.store(true);
  cancel_.store(true);
  cancelLoad_.store(true);
  wake_.notify_one();
}

void RenderSession::setChainView(int view) {
  chainView_.store(view, std::memory_order_relaxed);
  {
    std::lock_guard lock(mutex_);
    requests_->chainView = true;
  }
  wake_.notify_one();
}

void RenderSession::run() {
  while (!stop_.load()) {
    if (runOnce()) continue;
    std::unique_lock lock(mutex_);
    // Sleep until there is something to do; the timeout only bounds the cost of a lost wake-up.
    wake_.wait_for(lock, std::chrono::milliseconds(100), [&] {
      return stop_.load() || requests_->any() || (!paused_.load() && scene_ && !budgetReached_);
    });
  }
}

bool RenderSession::runOnce() {
  // Cleared before the queue is drained: an edit posted after the drain cancels the next
  // iteration, one drained here was meant for the iteration already cancelled.
  cancel_.store(stop_.load());
  bool step = false;
  {
    std::lock_guard lock(mutex_);
    step = requests_->step;
    requests_->step = false;
  }
  drainRequests();
  if (integratorStale_ && scene_) buildIntegrator();
  if (!scene_ || !integrator_) return false;
  checkBudget();
  if (!step && (paused_.load() || budgetReached_)) {
    // No iteration will publish the new view: show it in the frame already there.
    if (chainViewChanged_) republishChainView();
    chainViewChanged_ = false;
    return false;
  }
  chainViewChanged_ = false;
  if (!iterate()) return true;  // cancelled: the next turn drains what cancelled it
  checkBudget();
  publish();
  return true;
}

void RenderSession::drainRequests() {
  Requests taken;
  {
    std::lock_guard lock(mutex_);
    std::swap(taken, *requests_);
  }
  chainViewChanged_ = chainViewChanged_ || taken.chainView;
  if (taken.reference) loadReference(*taken.reference);
  if (!taken.edits.empty()) {
    applyEdits(taken.edits);
    {
      std::lock_guard lock(mutex_);
      appliedSettings_ = settings_;
    }
    appliedVersion_.fetch_add(1, std::memory_order_release);
  }
  // Snapshots are written on their own thread; waiting here keeps a session driven by
  // runOnce() (tests, scripts) deterministic: what was asked before is on disk after.
  snapshots_.waitIdle();
}

void RenderSession::applyEdits(std::vector<SessionEdit>& edits) {
  SessionSettings next = settings_;
  DisplaySettings nextDisplay = display_;
  CameraRig nextRig = rig_;
  bool reload = false;
  std::optional<EditTier> highest;
  for (SessionEdit& edit : edits) {
    SessionSettings trial = next;
    DisplaySettings trialDisplay = nextDisplay;
    if (edit.apply) edit.apply(trial, trialDisplay);
    if (std::string problem = validateSessionSettings(trial); !problem.empty()) {
      log_->warning("edit '" + edit.what + "' refused: " + problem);
      continue;
    }
    next = std::move(trial);
    nextDisplay = trialDisplay;
    if (edit.camera) {
      const CameraMove& m = *edit.camera;
      if (m.kind == CameraMove::Kind::Orbit) nextRig = orbitCamera(nextRig, m.a, m.b);
      if (m.kind == CameraMove::Kind::Pan) nextRig = panCamera(nextRig, m.a, m.b);
      if (m.kind == CameraMove::Kind::Dolly) nextRig = dollyCamera(nextRig, m.a);
    }
    reload = reload || edit.reloadScene;
    ++appliedEdits_[static_cast<int>(edit.tier)];
    if (!highest || edit.tier > *highest) highest = edit.tier;
    if (!edit.what.empty()) {
      std::string line = std::string(editTierName(edit.tier)) + " edit: " + edit.what;
      log_->info(line);
    }
  }
  if (!highest) return;
  const bool sceneChanged =
      next.scenePath != settings_.scenePath || next.cameraSpec != settings_.cameraSpec;
  if (*highest == EditTier::Scene && (reload || sceneChanged || !scene_)) {
    if (!loadScene(next)) {
      // Keep what was there, with the new non-scene settings.
      next.scenePath = settings_.scenePath;
      next.cameraSpec = settings_.cameraSpec;
      next.environment = settings_.environment;
    }
  } else if (*highest == EditTier::Scene) {
    rig_ = nextRig;
    if (next.environment != settings_.environment && !relight(next.environment))
      next.environment = settings_.environment;
  }
  settings_ = std::move(next);
  if (nextDisplay.chainView != display_.chainView) {
    // A display edit carries the view too (tests, scripts); setChainView only publishes it
    // sooner.
    chainView_.store(nextDisplay.chainView, std::memory_order_relaxed);
    chainViewChanged_ = true;
  }
  display_ = nextDisplay;
  if (*highest == EditTier::Display || !scene_) return;
  if (*highest == EditTier::Proposal && integrator_) {
    // Proposal settings reach the running chains from the next iteration, no reset (the path
    // tracer has none to apply).
    const std::string problem = integrator_->applyProposalSettings(settings_.photon);
    if (problem.empty()) return;
    log_->warning("proposal edit needs a reset: " + problem);
  }
  buildIntegrator();
}

bool RenderSession::loadScene(const SessionSettings& next) {
  const auto t0 = Clock::now();
  loadStart_ = t0;
  firstImageSeconds_ = -1.0;
  cancelLoad_.store(stop_.load());
  {
    std::lock_guard lock(loadMutex_);
    load_ = {true, next.scenePath, "", 0.0, 0.0};
  }
  LoadProgress progress;
  progress.cancel = &cancelLoad_;
  progress.report = [this, t0](const char* phase, double fraction) {
    std::lock_guard lock(loadMutex_);
    if (load_.phase != phase) log_->info("loading: " + std::string(phase));
    load_.phase = phase;
    load_.fraction = fraction;
    load_.seconds = secondsSince(t0);
  };
  struct Done {
    RenderSession* s;
    ~Done() {
      std::lock_guard lock(s->loadMutex_);
      s->load_.loading = false;
    }
  } done{this};
  try {
    auto scene = std::make_unique<Scene>(
        loadGltfScene(next.scenePath, next.environment, GeometryLayout::Instanced, &progress));
    std::vector<std::string> warnings = scene->warnings;
    const Camera camera = selectCamera(*scene, next.cameraSpec, &warnings);
    // Built beside the loaded scene's, so that a cancelled build leaves that one whole.
    auto bvh = std::make_unique<EmbreeBvh>(*scene, &progress);
    scene->loadPhases.push_back({"BVH", bvh->buildSeconds()});
    // The integrator references the old scene: drop it before it goes.
    integrator_.reset();
    bvh_ = std::move(bvh);
    scene_ = std::move(scene);
    rig_ = makeCameraRig(camera, scene_->bounds);
    {
      std::lock_guard lock(mutex_);
      postedWarnings_ = warnings;
    }
    ++sceneGeneration_;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "loaded %s in %.2fs (%s): %zu triangles stored, %llu drawn by %zu instances, "
                  "%zu lights, camera '%s'; effects: %s",
                  next.scenePath.c_str(), secondsSince(t0),
                  describeLoadPhases(scene_->loadPhases).c_str(), scene_->triangles.size(),
                  static_cast<unsigned long long>(scene_->drawnTriangleCount()),
                  scene_->instances.size(), scene_->lights.size(), camera.name.c_str(),
                  scene_->effects.describe().c_str());
    log_->info(line);
    for (const std::string& w : warnings) log_->warning(w);
    for (const std::string& ext : scene_->effects.ignoredExtensions)
      log_->warning("unsupported extension ignored: " + ext);
    return true;
  } catch (const LoadCancelled&) {
    log_->info("loading " + next.scenePath + " cancelled");
    return false;
  } catch (const std::exception& e) {
    log_->error(std::string("cannot load scene: ") + e.what());
    return false;
  }
}

bool RenderSession::relight(const EnvironmentSettings& environment) {
  // The integrator reads the scene's lights only while it iterates, never here (the render
  // thread, between iterations); the scene-tier edit rebuilds it afterwards either way.
  try {
    setEnvironment(*scene_, environment);
    log_->info("environment: " + environment.describe() +
               "; effects: " + scene_->effects.describe());
    return true;
  } catch (const std::exception& e) {
    log_->error(std::string("cannot set the environment: ") + e.what());
    return false;
  }
}

bool RenderSession::buildIntegrator() {
  integrator_.reset();
  try {
    integrator_ = makeIntegrator(*scene_, *bvh_, rig_.camera, settings_.method, settings_.photon);
  } catch (const std::exception& e) {
    log_->error(std::string("cannot start the integrator: ") + e.what());
    return false;
  }
  ++integratorGeneration_;
  elapsed_ = 0.0;
  lastAutosave_ = 0.0;
  history_.clear();
  warnedNoVisiblePath_ = false;
  droppedReported_ = 0;
  budgetReached_ = false;
  integratorStale_ = false;
  return true;
}

bool RenderSession::iterate() {
  const auto t0 = Clock::now();
  // A long photon iteration publishes its running estimate as it goes and stops when cancelled,
  // so the viewer refreshes and answers Esc within a second whatever an iteration costs.
  IterationControl control;
  control.cancel = &cancel_;
  control.progressPeriod = kRunningFramePeriod;
  control.onProgress = [this](const IterationProgress& p) { publishRunning(p); };
  integrator_->setChainImages(chainView_.load(std::memory_order_relaxed) != kEstimateView);
  if (!integrator_->step(&control)) {
    integratorStale_ = true;
    return false;
  }
  lastIterationSeconds_ = secondsSince(t0);
  elapsed_ += lastIterationSeconds_;

  const ProgressiveStats st = integrator_->progressiveStats();
  // Light sub-paths that never reach a measurement point: a photon method's failure alone.
  if (st.photon && !st.photon->visiblePathFound && !warnedNoVisiblePath_ && st.iterations >= 1) {
    log_->warning("no visible light path found yet");
    warnedNoVisiblePath_ = true;
  }
  if (st.droppedNonFinite > droppedReported_) {
    log_->warning(std::to_string(st.droppedNonFinite - droppedReported_) +
                  " non-finite contributions dropped");
    droppedReported_ = st.droppedNonFinite;
  }
  return true;
}

void RenderSession::recordHistory(const Image& image) {
  StatsHistory& h = history_;
  const ProgressiveStats progress = integrator_->progressiveStats();
  const uint64_t iterations = progress.iterations;
  if (iterations % h.stride != 0) return;
  h.seconds.push_back(static_cast<float>(elapsed_));
  if (const PhotonStats* photon = progress.photon) {  // the path tracer has no chains
    const PhotonStats& st = *photon;
    for (int c = 0; c < kChainCount; ++c) {
      const ChainReport& r = st.chains[c];
      h.normalization[c].push_back(static_cast<float>(r.normalization));
      h.acceptance[c].push_back(static_cast<float>(rate(r.acceptsIteration, r.proposalsIteration)));
    }
    for (int p = 0; p < kChainCount - 1; ++p) {
      const ExchangeReport& r = st.exchanges[p];
      h.swapRate[p].push_back(static_cast<float>(rate(r.acceptsIteration, r.attemptsIteration)));
    }
  }
  if (reference_ && reference_->width == image.width && reference_->height == image.height) {
    const ErrorMetrics m = computeErrorMetrics(image.rgb, reference_->rgb);
    h.error.push_back({elapsed_, iterations, m.relMse, m.rmse});
  }
  if (h.seconds.size() >= kHistoryCapacity) {
    thinByTwo(h.seconds);
    for (auto& v : h.normalization) thinByTwo(v);
    for (auto& v : h.acceptance) thinByTwo(v);
    for (auto& v : h.swapRate) thinByTwo(v);
    h.stride *= 2;
  }
  if (h.error.size() >= kHistoryCapacity) thinByTwo(h.error);
}

std::shared_ptr<SessionFrame> RenderSession::makeFrame() {
  auto frame = std::make_shared<SessionFrame>();
  frame->image.width = settings_.photon.width;
  frame->image.height = settings_.photon.height;
  frame->radius = integrator_->radii();
  frame->sampleCount = integrator_->sampleCounts();
  StatsSnapshot& s = frame->stats;
  const ProgressiveStats progress = integrator_->progressiveStats();
  // The panels read the method's own statistics from the snapshot, each method's in its field.
  if (progress.photon) s.photon = *progress.photon;
  if (progress.pathTracer) s.pathTracer = *progress.pathTracer;
  s.iterations = progress.iterations;
  s.lightPathsPerSecond = elapsed_ > 0.0 ? static_cast<double>(progress.paths) / elapsed_ : 0.0;
  s.settings = settings_;
  s.sceneName = settings_.scenePath;
  s.environment = settings_.environment.enabled() ? settings_.environment.describe() : "";
  s.cameraName = rig_.camera.name;
  s.view = rig_.camera;
  s.effects = scene_->effects.describe();
  s.integratorGeneration = integratorGeneration_;
  s.sceneGeneration = sceneGeneration_;
  s.appliedEdits = appliedEdits_;
  s.elapsedSeconds = elapsed_;
  s.iterationSeconds = lastIterationSeconds_;
  s.paused = paused_.load();
  s.budgetReached = budgetReached_;
  s.history = history_;
  s.referencePath = referencePath_;
  if (reference_ && reference_->width == frame->image.width &&
      reference_->height == frame->image.height)
    frame->reference = reference_;
  if (firstImageSeconds_ < 0.0) {
    firstImageSeconds_ = secondsSince(loadStart_);
    char line[96];
    std::snprintf(line, sizeof line, "first image %.2fs after loading began", firstImageSeconds_);
    log_->info(line);
  }
  s.firstImageSeconds = firstImageSeconds_;
  return frame;
}

void RenderSession::publishRunning(const IterationProgress& progress) {
  std::shared_ptr<SessionFrame> frame = makeFrame();
  frame->image.rgb = progress.radiance;
  frame->stats.running = true;
  frame->stats.directOnly = progress.directOnly;
  frame->stats.probing = progress.probing;
  frame->stats.seeding = progress.seeding;
  frame->stats.inFlight = progress.fraction;
  fillChainView(*frame);
  frame->sequence = ++sequence_;
  frames_.publish(std::move(frame));
}

void RenderSession::publish() {
  std::shared_ptr<SessionFrame> frame = makeFrame();
  frame->image.rgb = integrator_->radiance();
  fillChainView(*frame);
  recordHistory(frame->image);
  frame->stats.history = history_;
  if (!firstIterationLogged_) {
    firstIterationLogged_ = true;
    char line[96];
    std::snprintf(line, sizeof line, "first iteration done in %.2fs", lastIterationSeconds_);
    log_->info(line);
  }
  const uint64_t n = frame->stats.iterations;
  frame->sequence = ++sequence_;
  frames_.publish(std::move(frame));

  const bool byIterations =
      settings_.autosaveIterations > 0 && n % settings_.autosaveIterations == 0;
  const bool bySeconds =
      settings_.autosaveSeconds > 0.0 && elapsed_ - lastAutosave_ >= settings_.autosaveSeconds;
  if (byIterations || bySeconds) {
    lastAutosave_ = elapsed_;
    {
      std::lock_guard lock(mutex_);
      snapshots_.request(snapshotRequest(SnapshotKind::Autosave));
    }
    snapshots_.waitIdle();  // as before the writer thread: an autosave is on disk when it returns
  }
}

void RenderSession::fillChainView(SessionFrame& frame) const {
  frame.chainView = kEstimateView;
  frame.chainImage = Image{};
  const int view = chainView_.load(std::memory_order_relaxed);
  if (!integrator_ || !integrator_->hasChain(view)) return;
  // One image per frame, and only while it is shown: at 512² a copy of 3 MB instead of 12.
  frame.chainImage = Image{frame.image.width, frame.image.height, integrator_->chainRadiance(view)};
  frame.chainView = view;
}

void RenderSession::republishChainView() {
  const std::shared_ptr<const SessionFrame> latest = frames_.latest();
  // A frame of an earlier integrator would pair its estimate with this one's chain image.
  if (!latest || !integrator_ || latest->stats.integratorGeneration != integratorGeneration_ ||
      latest->stats.sceneGeneration != sceneGeneration_)
    return;
  auto frame = std::make_shared<SessionFrame>(*latest);
  fillChainView(*frame);
  frame->sequence = ++sequence_;
  frames_.publish(std::move(frame));
}

void RenderSession::checkBudget() {
  if (budgetReached_) {
    // A raised budget lets the render continue.
    const uint64_t n = iterationsDone();
    const bool stillReached =
        (settings_.budgetIterations > 0 && n >= settings_.budgetIterations) ||
        (settings_.budgetSeconds > 0.0 && elapsed_ >= settings_.budgetSeconds);
    budgetReached_ = stillReached;
    return;
  }
  const uint64_t n = iterationsDone();
  if ((settings_.budgetIterations > 0 && n >= settings_.budgetIterations) ||
      (settings_.budgetSeconds > 0.0 && elapsed_ >= settings_.budgetSeconds)) {
    budgetReached_ = true;
    char line[160];
    std::snprintf(line, sizeof line, "budget reached: %llu iterations in %.1fs",
                  static_cast<unsigned long long>(n), elapsed_);
    log_->info(line);
  }
}

uint64_t RenderSession::iterationsDone() const {
  return integrator_ ? integrator_->progressiveStats().iterations : 0;
}

void RenderSession::loadReference(const std::string& path) {
  if (path.empty()) {
    reference_.reset();
    referencePath_.clear();
    log_->info("reference unloaded");
    return;
  }
  try {
    auto image = std::make_shared<Image>(readExr(path));
    if (image->width != settings_.photon.width || image->height != settings_.photon.height)
      log_->warning("reference " + path + " is " + std::to_string(image->width) + "x" +
                    std::to_string(image->height) + ", the render " +
                    std::to_string(settings_.photon.width) + "x" +
                    std::to_string(settings_.photon.height) +
                    ": no error metrics until the sizes match");
    else
      log_->info("reference loaded: " + path);
    reference_ = std::move(image);
    referencePath_ = path;
    history_.error.clear();
  } catch (const std::exception& e) {
    log_->error(std::string("cannot load reference: ") + e.what());
  }
}

}  // namespace quartet
