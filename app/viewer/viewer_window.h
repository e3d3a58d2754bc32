#pragma once
// The viewer's window: GLFW + GL 3.3 core, the display shaders, the ImGui panels, mouse camera
// and keys; the session runs on its own render thread meanwhile.
#include <string>

#include "session/session_settings.h"

namespace quartet {

struct ViewerOptions {
  int windowWidth = 1600, windowHeight = 900;
  std::string reference;  // EXR to compare against, "" for none
  bool startPaused = false;
  int renderNice = 10;  // the render threads' nice increment (RenderThread)
};

// Returns the process exit code: 0 after Esc or closing the window, 2 when no window can open.
int runViewer(const SessionSettings& settings, const DisplaySettings& display,
              const ViewerOptions& options);

}  // namespace quartet
