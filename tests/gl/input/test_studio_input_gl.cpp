// Real X input at a forced low frame rate: a visible GLFW window with the studio's callbacks and the ImGui GLFW
// backend (as the executable sets them up), keys and clicks faked at the X server with XTest, and frames 0.3 s
// apart in which each tap's press and release arrive together, between two frames. Debian's Dear ImGui 1.86 reads
// the key state once per frame: without the studio's input queue these taps were all lost, a 0.5 s hold of Ctrl+Z
// undid two steps, and a quick drag from a marker painted.
#include <gtest/gtest.h>

#include <X11/keysym.h>
#include <chrono>
#include <imgui_impl_glfw.h>
#include <thread>

#include "gl_test_context.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"
#include "window_callbacks.h"
#include "x_test_input.h"

namespace {

using test_support::HeadlessImGui;

constexpr double kFrameSeconds = 0.3; // about what Mesa's software GL gives the studio

// A visible window (input needs a mapped, focused window) with the ImGui GLFW backend and the studio's callbacks.
struct InputWindow {
  test_support::ScopedConfig config;
  GLFWwindow* window = nullptr;
  std::unique_ptr<HeadlessImGui> imgui;
  render::MockRenderer renderer; // what is drawn does not matter here; the window and its events do
  std::unique_ptr<studio::Studio> app;
  test_support::XTestInput x;
  bool backend = false;

  bool create(std::string& why) {
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    window = glfwCreateWindow(960, 600, "test_gl input", nullptr, nullptr);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    if (window == nullptr) return why = "cannot create a visible window", false;
    imgui = std::make_unique<HeadlessImGui>(960.0f, 600.0f);
    ImGui_ImplGlfw_InitForOpenGL(window, false); // as StudioWindow does: the studio's callbacks queue the input
    backend = true;
    app = std::make_unique<studio::Studio>(renderer, test_support::quietStudioOptions());
    studio::installWindowCallbacks(window, app.get());
    if (!x.open(why)) return false;
    // Focus: without a window manager, GLFW sets the X input focus itself.
    glfwFocusWindow(window);
    x.moveTo(window, 480, 300);
    x.flush();
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!glfwGetWindowAttrib(window, GLFW_FOCUSED) && std::chrono::steady_clock::now() < end) {
      glfwPollEvents();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!glfwGetWindowAttrib(window, GLFW_FOCUSED)) return why = "the window did not get the keyboard focus", false;
    return true;
  }
  ~InputWindow() {
    if (window != nullptr) studio::installWindowCallbacks(window, nullptr);
    app.reset();
    if (backend) ImGui_ImplGlfw_Shutdown();
    imgui.reset();
    if (window != nullptr) glfwDestroyWindow(window);
  }
  // One frame as the executable runs it, told that kFrameSeconds passed.
  void frame() {
    glfwPollEvents();
    ImGui_ImplGlfw_NewFrame();
    app->frameTick(kFrameSeconds);
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i)
      frame();
  }
  // Presses then releases the keys (in reverse order), all between two frames, then lets the frames run.
  void tap(std::initializer_list<KeySym> keys) {
    for (KeySym k : keys)
      x.key(k, true);
    for (auto it = std::rbegin(keys); it != std::rend(keys); ++it)
      x.key(*it, false);
    x.flush();
    frames(4);
  }
};

#define MOCAPBLEND_INPUT_WINDOW(w)                                                                                     \
  MOCAPBLEND_REQUIRE_GL();                                                                                             \
  InputWindow w;                                                                                                       \
  {                                                                                                                    \
    std::string why_window;                                                                                            \
    if (!w.create(why_window)) {                                                                                       \
      if (test_support::glTestsRequired()) FAIL() << why_window;                                                       \
      GTEST_SKIP() << why_window;                                                                                      \
    }                                                                                                                  \
  }

TEST(StudioInputGl, OneFramePressReleasePairsAtALowFrameRateAreAllSeen) {
  MOCAPBLEND_INPUT_WINDOW(w);
  studio::Studio& app = *w.app;
  ASSERT_TRUE(app.openProject(test_support::writeSample(w.config.dir))) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  w.frames(2);
  ASSERT_GT(app.clock().frameCount(), 10);
  // The six taps the issue found ignored: X, Esc, F1, W, Right, Ctrl+Z.
  w.tap({XK_x});
  EXPECT_TRUE(app.mirror()) << "X";
  w.tap({XK_F1});
  EXPECT_TRUE(app.helpVisible()) << "F1";
  w.tap({XK_Escape});
  EXPECT_FALSE(app.helpVisible()) << "Esc";
  w.tap({XK_w});
  EXPECT_TRUE(app.display().wireframe) << "W";
  w.tap({XK_Right});
  w.tap({XK_Right});
  EXPECT_EQ(app.clock().frame(), 2) << "Right, twice";
  ASSERT_TRUE(app.addRegion("one"));
  ASSERT_TRUE(app.addRegion("two"));
  w.tap({XK_Control_L, XK_z});
  EXPECT_EQ(app.document()->regionCount(), 5) << "Ctrl+Z";
  // Two taps of the same key, 30 ms apart, between two frames: both are seen.
  w.x.key(XK_x, true);
  w.x.key(XK_x, false);
  w.x.key(XK_x, true, 30);
  w.x.key(XK_x, false);
  w.x.flush();
  w.frames(6);
  EXPECT_TRUE(app.mirror()) << "X X toggles twice";
}

TEST(StudioInputGl, HalfSecondHoldOfCtrlZUndoesExactlyOneStep) {
  MOCAPBLEND_INPUT_WINDOW(w);
  studio::Studio& app = *w.app;
  ASSERT_TRUE(app.openProject(test_support::writeSample(w.config.dir))) << app.error();
  w.frames(1);
  ASSERT_TRUE(app.addRegion("one"));
  ASSERT_TRUE(app.addRegion("two"));
  ASSERT_TRUE(app.addRegion("three"));
  w.x.key(XK_Control_L, true);
  w.x.key(XK_z, true);
  w.x.flush();
  // Held for 0.5 s of real time at 0.3 s per frame (ImGui's own repeat delay is 0.275 s).
  const auto release = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
  while (std::chrono::steady_clock::now() < release) {
    w.frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  w.x.key(XK_z, false);
  w.x.key(XK_Control_L, false);
  w.x.flush();
  w.frames(3);
  EXPECT_EQ(app.document()->regionCount(), 6) << "one step undone";
  EXPECT_EQ(app.document()->undo.undoCount(), 2);
}

TEST(StudioInputGl, QuickDragFromAMarkerMovesItAndDoesNotPaint) {
  MOCAPBLEND_INPUT_WINDOW(w);
  studio::Studio& app = *w.app;
  ASSERT_TRUE(app.openProject(test_support::writeSample(w.config.dir))) << app.error();
  w.frames(3);
  studio::Document& doc = *app.document();
  const int q = test_support::interiorMarker(doc);
  ASSERT_GE(q, 0);
  const std::string name = doc.project.face_markers[q];
  const Eigen::Vector2d start = doc.project.marker_uv.at(name);
  const std::vector<float> masks = doc.masks.image.data;
  app.display().drag_markers = true; // the marker tool
  const glm::vec2 p = app.uvToScreen({static_cast<float>(start.x()), static_cast<float>(start.y())});
  const int x0 = static_cast<int>(std::lround(p.x)), y0 = static_cast<int>(std::lround(p.y));
  // Press on the marker, move 16 px right, release: all between two frames.
  w.x.moveTo(w.window, x0, y0);
  w.x.button(1, true);
  w.x.moveTo(w.window, x0 + 8, y0);
  w.x.moveTo(w.window, x0 + 16, y0);
  w.x.button(1, false);
  w.x.flush();
  w.frames(5);
  EXPECT_EQ(doc.masks.image.data, masks) << "the drag painted instead of moving the marker";
  const double expected_du = 16.0 / (app.uvToScreen({1.0f, 0.0f}).x - app.uvToScreen({0.0f, 0.0f}).x);
  EXPECT_NEAR(doc.project.marker_uv.at(name).x() - start.x(), expected_du, 0.6 * expected_du / 16.0 + 1e-4);
  EXPECT_EQ(doc.undo.undoCount(), 1) << "one step: Move " << name;
  EXPECT_EQ(app.draggedMarker(), -1);
}

} // namespace
