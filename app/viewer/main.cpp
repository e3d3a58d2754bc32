// quartet: the interactive progressive viewer. `quartet [SCENE.gltf] [render options]`.
#include <CLI/CLI.hpp>

#include "../cli_support.h"
#include "../environment_options.h"
#include "../setting_options.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "session/render_session.h"
#include "viewer_window.h"

namespace {

using namespace quartet;

int fail(const std::string& message) {
  return quartet::failWith("quartet", message);
}

}  // namespace

int main(int argc, char** argv) {
  SessionSettings s;
  s.scenePath = QUARTET_DEFAULT_SCENE;
  s.photon.width = 512;
  s.photon.height = 512;
  DisplaySettings display;
  ViewerOptions viewer;
  std::string tonemap = "clamp";
  CLI::App app{
      "quartet: the interactive progressive renderer. Opens SCENE (default: the Cornell box) in a "
      "window,\n"
      "refines it until paused or the budget is reached. Keys: Space pause, R reset, F false "
      "colour,\n"
      "+/- exposure, Ctrl+S snapshot, Esc quit. Mouse: drag orbit, shift+drag pan, right drag "
      "dolly,\n"
      "wheel zoom, middle drag moves the image. Headless rendering: quartet-render."};
  app.add_option("scene", s.scenePath, "glTF 2.0 scene (.gltf or .glb)")->capture_default_str();
  addSettingOptions(app, s);
  EnvironmentOptions environment;
  addEnvironmentOptions(app, environment);
  app.add_option("--exposure", display.exposureStops, "display exposure in stops")
      ->capture_default_str();
  app.add_option("--tonemap", tonemap, "clamp or aces")->capture_default_str();
  app.add_option("--reference", viewer.reference,
                 "reference EXR for the Convergence panel and difference views");
  app.add_option("--window-width", viewer.windowWidth, "window width")->capture_default_str();
  app.add_option("--window-height", viewer.windowHeight, "window height")->capture_default_str();
  app.add_flag("--paused", viewer.startPaused, "start paused (Space plays)");
  app.add_option("--render-nice", viewer.renderNice,
                 "nice increment of the render threads, so the GUI stays responsive (0..19)")
      ->check(CLI::Range(0, 19))
      ->capture_default_str();
  if (std::optional<int> code = quartet::parseCommandLine(app, argc, argv, "quartet")) return *code;
  s.environment = environment.settings();
  if (auto curve = parseToneCurve(tonemap))
    display.curve = *curve;
  else
    return fail("unknown --tonemap '" + tonemap + "' (clamp, aces)");
  if (std::string problem = validateSessionSettings(s); !problem.empty()) return fail(problem);
  if (std::string problem = environmentFileProblem(s.environment); !problem.empty())
    return fail(problem);
  if (viewer.windowWidth < 64 || viewer.windowHeight < 64)
    return fail("the window must be at least 64x64");

  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland))
    return fail(
        "no display (DISPLAY is not set): to render headless use quartet-render SCENE --out PREFIX "
        "--iterations N");
  return runViewer(s, display, viewer);
}
