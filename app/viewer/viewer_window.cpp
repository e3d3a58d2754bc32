#include "viewer_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "frame_times.h"
#include "gl_display.h"
#include "image_updates.h"
#include "panels.h"
#include "session/render_thread.h"

namespace quartet {
namespace {

using Clock = std::chrono::steady_clock;

// Key presses and dropped files, collected by GLFW callbacks and handled once per frame. A
// queue, not ImGui's key state: ImGui 1.86 loses a press and release within one frame at low
// frame rates (deps.md pitfall 8), and xdotool sends exactly that.
struct WindowEvents {
  struct Key {
    int key, mods;
  };
  std::vector<Key> keys;
  std::vector<std::string> drops;
};

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT)
    static_cast<WindowEvents*>(glfwGetWindowUserPointer(window))->keys.push_back({key, mods});
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
  auto* events = static_cast<WindowEvents*>(glfwGetWindowUserPointer(window));
  for (int i = 0; i < count; ++i) events->drops.emplace_back(paths[i]);
}

// Where the image lies in the framebuffer: fitted to the window, then zoomed and panned.
struct ImagePlacement {
  float pixelSize = 1.f;  // framebuffer pixels per image pixel
  float left = 0.f, top = 0.f;
};

ImagePlacement placeImage(const ui::UiState& ui, int imageW, int imageH, int fbW, int fbH) {
  ImagePlacement p;
  const float fit = std::min(float(fbW) / float(imageW), float(fbH) / float(imageH));
  p.pixelSize = fit * ui.zoom;
  p.left = 0.5f * float(fbW) + ui.panX - 0.5f * float(imageW) * p.pixelSize;
  p.top = 0.5f * float(fbH) + ui.panY - 0.5f * float(imageH) * p.pixelSize;
  return p;
}

void handleKeys(WindowEvents& events, GLFWwindow* window, RenderSession& session, ui::UiState& ui) {
  const bool typing = ImGui::GetIO().WantTextInput;
  for (const WindowEvents::Key& k : events.keys) {
    const bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0;
    if (k.key == GLFW_KEY_ESCAPE && !typing) {
      // During a load Esc stops the load and keeps the viewer; otherwise it quits.
      if (session.loadStatus().loading)
        session.cancelLoad();
      else
        glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
    if (typing) continue;
    if (ctrl && k.key == GLFW_KEY_S) session.requestSnapshot();
    if (ctrl) continue;
    if (k.key == GLFW_KEY_SPACE) session.setPaused(!session.paused());
    if (k.key == GLFW_KEY_R) session.post(makeEdit(EditTier::Estimator, "reset", nullptr));
    if (k.key == GLFW_KEY_F)
      ui.display.mode =
          ui.display.mode == DisplayMode::FalseColor ? DisplayMode::Color : DisplayMode::FalseColor;
    if (k.key == GLFW_KEY_EQUAL || k.key == GLFW_KEY_KP_ADD) ui.display.exposureStops += 0.5f;
    if (k.key == GLFW_KEY_MINUS || k.key == GLFW_KEY_KP_SUBTRACT) ui.display.exposureStops -= 0.5f;
  }
  events.keys.clear();
  for (const std::string& path : events.drops) {
    // An .exr or .hdr lights the scene as its environment; anything else opens as a scene.
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".exr" || ext == ".hdr") {
      EnvironmentSettings& e = ui.settings.environment;
      e.file = ui.environmentPathInput = path;
      const EnvironmentSettings value = e;
      ui::postSetting(session, EditTier::Scene, "environment map " + path,
                      [value](SessionSettings& s) { s.environment = value; });
      continue;
    }
    ui.settings.scenePath = ui.scenePathInput = path;
    ui::postSetting(session, EditTier::Scene, "open " + path,
                    [path](SessionSettings& s) { s.scenePath = path; });
  }
  events.drops.clear();
}

// Mouse over the image (not over a panel): camera moves post scene-tier edits, one per kind
// per frame; the wheel and the middle button move the view only.
void handleMouse(GLFWwindow* window, RenderSession& session, ui::UiState& ui,
                 const ImagePlacement& place, int fbW, int fbH) {
  ImGuiIO& io = ImGui::GetIO();
  int winW = 1, winH = 1;
  glfwGetWindowSize(window, &winW, &winH);
  const float toFbX = float(fbW) / float(std::max(winW, 1)),
              toFbY = float(fbH) / float(std::max(winH, 1));
  const float mx = io.MousePos.x * toFbX, my = io.MousePos.y * toFbY;
  ui.hover.valid = false;
  if (ui.frame && !io.WantCaptureMouse && io.MousePos.x > -1e6f) {
    const int x = int(std::floor((mx - place.left) / place.pixelSize));
    const int y = int(std::floor((my - place.top) / place.pixelSize));
    if (x >= 0 && y >= 0 && x < ui.frame->image.width && y < ui.frame->image.height)
      ui.hover = {true, x, y};
  }
  if (io.WantCaptureMouse) return;
  const float dx = io.MouseDelta.x * toFbX, dy = io.MouseDelta.y * toFbY;
  const bool moved = dx != 0.f || dy != 0.f;
  const float imageHeight = ui.frame ? float(ui.frame->image.height) * place.pixelSize : float(fbH);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.f) && moved) {
    if (io.KeyShift)
      session.post(makeCameraEdit({CameraMove::Kind::Pan, dx / imageHeight, dy / imageHeight}));
    else
      session.post(makeCameraEdit({CameraMove::Kind::Orbit, -dx * 0.005f, dy * 0.005f}));
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.f) && dy != 0.f)
    session.post(makeCameraEdit({CameraMove::Kind::Dolly, std::exp(dy * 0.01f), 0.f}));
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.f)) ui.panX += dx, ui.panY += dy;
  if (io.MouseWheel != 0.f) {
    // Zoom about the cursor: the image point under it stays put.
    const float before = ui.zoom;
    ui.zoom = std::clamp(ui.zoom * std::pow(1.15f, io.MouseWheel), 0.125f, 32.f);
    const float k = ui.zoom / before;
    const float cx = 0.5f * float(fbW) + ui.panX, cy = 0.5f * float(fbH) + ui.panY;
    ui.panX = mx - (mx - cx) * k - 0.5f * float(fbW);
    ui.panY = my - (my - cy) * k - 0.5f * float(fbH);
  }
}

}  // namespace

int runViewer(const SessionSettings& settings, const DisplaySettings& display,
              const ViewerOptions& options) {
  if (!glfwInit()) {
    std::fprintf(
        stderr,
        "quartet: cannot open a window (GLFW failed to initialise); to render headless use "
        "quartet-render SCENE --out PREFIX --iterations N\n");
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const std::string title =
      "Quartet - " + std::filesystem::path(settings.scenePath).filename().string();
  GLFWwindow* window =
      glfwCreateWindow(options.windowWidth, options.windowHeight, title.c_str(), nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr,
                 "quartet: cannot create an OpenGL 3.3 core window; to render headless use "
                 "quartet-render\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  WindowEvents events;
  glfwSetWindowUserPointer(window, &events);
  // Installed before ImGui's, which chain to them.
  glfwSetKeyCallback(window, onKey);
  glfwSetDropCallback(window, onDrop);

  int exitCode = 0;
  {
    GlDisplay gl;
    if (std::string problem = gl.init(); !problem.empty()) {
      std::fprintf(stderr, "quartet: %s\n", problem.c_str());
      glfwDestroyWindow(window);
      glfwTerminate();
      return 1;
    }
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");

    SessionLog log;
    RenderSession session(settings, display, &log);
    ui::UiState ui = ui::makeUiState(settings, display);
    if (!options.reference.empty()) {
      ui.referencePathInput = options.reference;
      ui.panels.convergence = true;
      session.requestReference(options.reference);
    }
    session.setPaused(options.startPaused);
    log.info("viewer: " + std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) +
             ", OpenGL " + reinterpret_cast<const char*>(glGetString(GL_VERSION)));
    RenderThread renderThread(session, options.renderNice);
    if (options.renderNice > 0)
      log.info("viewer: render threads at nice +" + std::to_string(options.renderNice) +
               ", so the GUI frame comes first");
    FrameTimes frameTimes;
    auto lastPresent = Clock::now();
    const Image* uploadedReference = nullptr;
    const Image* uploadedImage = nullptr;  // of ui.frame: the estimate or its chain image
    ImageUpdates imageUpdates;
    while (!glfwWindowShouldClose(window)) {
      // Wakes on input or after a frame's time: the GUI redraws at most ~60 times a second and
      // leaves the cores to the render thread otherwise.
      glfwWaitEventsTimeout(1.0 / 60.0);
      const auto frameStart = Clock::now();
      if (auto frame = session.frames().takeIfNew()) {
        imageUpdates.add(frameStart, !ui.frame || frame->image.rgb != ui.frame->image.rgb);
        ui.frame = std::move(frame);
        uploadedImage = nullptr;
        if (ui.frame->reference.get() != uploadedReference) {
          uploadedReference = ui.frame->reference.get();
          gl.uploadReference(uploadedReference);
        }
      }
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      int fbW = 1, fbH = 1;
      glfwGetFramebufferSize(window, &fbW, &fbH);
      const int imageW = ui.frame ? ui.frame->image.width : settings.photon.width;
      const int imageH = ui.frame ? ui.frame->image.height : settings.photon.height;
      const ImagePlacement place = placeImage(ui, imageW, imageH, fbW, fbH);
      handleKeys(events, window, session, ui);
      handleMouse(window, session, ui, place, fbW, fbH);
      ui::drawAllPanels(session, ui);
      ImGui::Render();

      glViewport(0, 0, fbW, fbH);
      glClearColor(0.1f, 0.1f, 0.11f, 1.f);
      glClear(GL_COLOR_BUFFER_BIT);
      DisplayQuad quad;
      quad.halfWidth = 0.5f * float(imageW) * place.pixelSize / float(fbW) * 2.f;
      quad.halfHeight = 0.5f * float(imageH) * place.pixelSize / float(fbH) * 2.f;
      quad.centerX = 2.f * ui.panX / float(fbW);
      quad.centerY = -2.f * ui.panY / float(fbH);
      if (ui.frame && &ui.frame->shownImage(ui.display.chainView) != uploadedImage) {
        // After the panels: switching back to the estimate shows at once.
        uploadedImage = &ui.frame->shownImage(ui.display.chainView);
        gl.uploadImage(*uploadedImage);
      }
      gl.draw(ui.display, quad);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ui.guiFrameMilliseconds =
          std::chrono::duration<double, std::milli>(Clock::now() - frameStart).count();
      glfwSwapBuffers(window);
      const auto presented = Clock::now();
      ui.frameIntervalMilliseconds =
          std::chrono::duration<double, std::milli>(presented - lastPresent).count();
      lastPresent = presented;
      frameTimes.add(ui.guiFrameMilliseconds, ui.frameIntervalMilliseconds);
      if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        log.warning("OpenGL error " + std::to_string(error));
    }
    log.info("viewer: quit after " + frameTimes.summary());
    log.info("viewer: " + imageUpdates.summary(Clock::now()));
    // renderThread stops and joins here, before the session and GL objects go.
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exitCode;
}

}  // namespace quartet
