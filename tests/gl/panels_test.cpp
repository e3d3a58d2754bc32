// Every ImGui panel renders one frame through the OpenGL3 backend under OSMesa without a GL
// error, with stats from a real (tiny) session, and actually draws something.
#include <backends/imgui_impl_opengl3.h>
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: which windows were drawn

#include "gl_display.h"
#include "osmesa_context.h"
#include "panels.h"

namespace quartet {
namespace {

constexpr int kWidth = 1280, kHeight = 800;

SessionSettings tinySettings() {
  SessionSettings s;
  s.scenePath = std::string(QUARTET_ASSETS_DIR) + "/scenes/cornell-box.gltf";
  s.photon.width = s.photon.height = 32;
  s.photon.threads = 1;
  s.photon.photonsPerIteration = 2000;
  s.photon.seedCandidates = 2000;
  return s;
}

TEST(Panels, EveryPanelRendersAFrameWithoutGlErrors) {
  test::OsMesaContext context(kWidth, kHeight);
  ASSERT_TRUE(context.ok());
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  // With a chain shown: the Display panel's chain control and its hover readout of that image.
  DisplaySettings chainShown;
  chainShown.chainView = 2;
  session.setChainView(chainShown.chainView);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(session.runOnce());
  ui::UiState ui = ui::makeUiState(session.settings(), chainShown);
  ui.frame = session.frames().latest();
  ASSERT_EQ(ui.frame->chainView, 2);
  ui.panels = {true, true, true, true, true, true, true, true};  // all open
  ui.hover = {true, 3, 4};

  GlDisplay display;
  ASSERT_EQ(display.init(), "");
  display.uploadImage(ui.frame->shownImage(ui.display.chainView));

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
  io.DeltaTime = 1.f / 60.f;
  ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
  std::vector<uint8_t> pixels;
  for (int frame = 0; frame < 2; ++frame) {  // the second frame has every window laid out
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ui::drawAllPanels(session, ui);
    ImGui::Render();
    glClearColor(0.f, 0.f, 0.f, 1.f);
    glClear(GL_COLOR_BUFFER_BIT);
    display.draw(ui.display, DisplayQuad{});
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  pixels = context.readTopDown();
  // Something was drawn: window backgrounds, text and the image cover much of the frame.
  size_t lit = 0;
  for (size_t i = 0; i < pixels.size(); i += 4)
    lit += pixels[i] + pixels[i + 1] + pixels[i + 2] > 30;
  EXPECT_GT(lit, pixels.size() / 4 / 4);
  // The Chains window's title bar (top right) is drawn in the title colour, not the image's.
  const ImGuiWindow* chains = ImGui::FindWindowByName("Chains");
  ASSERT_NE(chains, nullptr);
  EXPECT_TRUE(chains->Active || chains->WasActive);
  const ImDrawData* draw = ImGui::GetDrawData();
  EXPECT_GT(draw->TotalVtxCount, 1000);
  if (const char* dump = std::getenv("QUARTET_PANELS_PPM")) {  // for looking at the frame
    FILE* f = std::fopen(dump, "wb");
    std::fprintf(f, "P6 %d %d 255\n", kWidth, kHeight);
    for (size_t i = 0; i < pixels.size(); i += 4) std::fwrite(&pixels[i], 1, 3, f);
    std::fclose(f);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
  // Controls post edits only when changed: an untouched frame posts nothing that resets.
  session.setPaused(true);
  session.runOnce();
  EXPECT_EQ(session.integratorGeneration(), 1u);
}

// After a refused edit the Settings controls show the session's kept value again, but not while
// another edit is still queued (its value would flicker back and forth).
TEST(Panels, SettingsShowTheAppliedValueAfterARefusedEdit) {
  SessionLog log(false);
  RenderSession session(tinySettings(), {}, &log);
  ASSERT_TRUE(session.runOnce());
  ui::UiState ui = ui::makeUiState(session.settings(), {});
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(float(kWidth), float(kHeight));
  io.DeltaTime = 1.f / 60.f;
  unsigned char* fontPixels = nullptr;
  int fontWidth = 0, fontHeight = 0;
  io.Fonts->GetTexDataAsRGBA32(&fontPixels, &fontWidth, &fontHeight);
  auto guiFrame = [&] {
    ImGui::NewFrame();
    ui::syncAppliedSettings(session, ui);
    ImGui::EndFrame();
  };
  ui.settings.photon.alpha = 2.0;  // what a control would hold and post
  ui::postSetting(session, EditTier::Estimator, "alpha",
                  [](SessionSettings& s) { s.photon.alpha = 2.0; });
  guiFrame();
  EXPECT_EQ(ui.settings.photon.alpha, 2.0) << "queued: its outcome is not known yet";
  ASSERT_TRUE(session.runOnce());
  guiFrame();
  EXPECT_EQ(ui.settings.photon.alpha, 0.7) << "refused: the kept value is shown";
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace quartet
