#pragma once
// One ImGui window per file (architecture.md "Layout"); each draws from UiState and talks to the
// session through its public API only.
#include "ui_state.h"

namespace quartet::ui {

void drawRenderPanel(RenderSession& session, UiState& ui);
void drawDisplayPanel(RenderSession& session, UiState& ui);
void drawChainsPanel(UiState& ui);
void drawSwapsPanel(UiState& ui);
void drawSettingsPanel(RenderSession& session, UiState& ui);
void drawConvergencePanel(RenderSession& session, UiState& ui);
void drawSnapshotPanel(RenderSession& session, UiState& ui);
void drawLogPanel(RenderSession& session, UiState& ui);
void drawLoadPanel(const RenderSession& session);

// Every open panel, and the main menu bar that opens and closes them.
void drawAllPanels(RenderSession& session, UiState& ui);

}  // namespace quartet::ui
