#pragma once
// What the panels share on the GUI thread: the frame being shown, the display settings (display
// tier: applied by the GUI at once), the settings the controls edit, window visibility and the
// hover readout. Panels read the session only through its public API (post, pause, step,
// snapshot, reference, log).
#include <memory>
#include <string>
#include <vector>

#include "session/render_session.h"

namespace quartet::ui {

struct PanelVisibility {
  bool render = true, display = true, chains = true, swaps = true, settings = true;
  bool convergence = false, snapshot = false, log = true;
};

struct HoverReadout {
  bool valid = false;
  int x = 0, y = 0;
};

struct UiState {
  std::shared_ptr<const SessionFrame> frame;  // the newest frame taken from the session
  DisplaySettings display;                    // applied by the GUI at once
  DisplaySettings postedDisplay;              // last sent to the session (for snapshots)
  SessionSettings settings;                   // what the Settings controls show and edit
  uint64_t appliedSettingsVersion = 0;        // of the session's settings last copied in
  PanelVisibility panels;
  HoverReadout hover;
  float zoom = 1.f;                        // image pixels per framebuffer pixel × fit
  float panX = 0.f, panY = 0.f;            // in framebuffer pixels
  double guiFrameMilliseconds = 0.0;       // CPU time of the last GUI frame
  double frameIntervalMilliseconds = 0.0;  // between the last two presents
  std::string scenePathInput, referencePathInput, snapshotFolderInput, environmentPathInput;
  std::vector<LogLine> log;
  uint64_t logCursor = 0;
  bool scrollLogToBottom = false;
};

// Initial state for a session started with these settings.
UiState makeUiState(const SessionSettings& settings, const DisplaySettings& display);

// Sends the display settings to the session when they changed (so snapshots record them).
void syncDisplaySettings(RenderSession& session, UiState& ui);

// Copies the session's applied settings into ui.settings once they change (an edit applied or
// refused), so a refused value does not stay on screen; waits while an edit is still queued or
// a control is being edited, so neither a value in flight nor a drag is overwritten.
void syncAppliedSettings(const RenderSession& session, UiState& ui);

// A small "[tier]" label after a control: what a change will cost.
void tierLabel(EditTier tier);

// Posts an edit that sets one setting (f applies the new value to a SessionSettings).
template <typename F>
void postSetting(RenderSession& session, EditTier tier, std::string what, F f) {
  session.post(
      makeEdit(tier, std::move(what), [f](SessionSettings& s, DisplaySettings&) { f(s); }));
}

}  // namespace quartet::ui
