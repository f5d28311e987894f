// The studio's input queue and event-driven frames, headless: events pushed the way the GLFW callbacks push them
// reach ImGui one state change per frame, so taps shorter than a frame, clicks followed by a move and typed text
// survive a low frame rate; a held key repeats only as the OS repeats it; and the loop may sleep when nothing
// happens, but not while something plays, paints, runs or settles.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "input_queue.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"
#include "ui_wake.h"

namespace {

using test_support::HeadlessImGui;
using Key = studio::InputQueue::KeyAction;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui-input"));

TEST(InputQueue, TapWithinOneFrameIsSeenDownThenUp) {
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  studio::InputQueue queue;
  queue.key(GLFW_KEY_X, Key::kPress);
  queue.key(GLFW_KEY_X, Key::kRelease);
  queue.key(GLFW_KEY_X, Key::kPress);
  queue.key(GLFW_KEY_X, Key::kRelease);
  const bool expected[] = {true, false, true, false, false};
  for (const bool down : expected) {
    queue.feed(io);
    EXPECT_EQ(io.KeysDown[GLFW_KEY_X], down);
  }
  EXPECT_TRUE(queue.empty());
  // Ctrl and Z in one frame: both apply at once, and the modifier follows the keys.
  queue.key(GLFW_KEY_LEFT_CONTROL, Key::kPress);
  queue.key(GLFW_KEY_Z, Key::kPress);
  queue.feed(io);
  EXPECT_TRUE(io.KeyCtrl);
  EXPECT_TRUE(io.KeysDown[GLFW_KEY_Z]);
  // OS repeats are counted in the frame they are fed, after the press was seen.
  queue.key(GLFW_KEY_Z, Key::kRepeat);
  queue.key(GLFW_KEY_Z, Key::kRepeat);
  queue.key(GLFW_KEY_Z, Key::kRelease);
  queue.feed(io);
  EXPECT_EQ(queue.repeats(GLFW_KEY_Z), 2);
  EXPECT_FALSE(io.KeysDown[GLFW_KEY_Z]);
  queue.feed(io);
  EXPECT_EQ(queue.repeats(GLFW_KEY_Z), 0);
}

TEST(InputQueue, ClickIsSeenWhereItHappenedAndADragsLastPositionWhileDown) {
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  studio::InputQueue queue;
  // Move to A, press, move to B and C, release: all before one frame.
  queue.cursor(100.0f, 100.0f);
  queue.mouseButton(0, true);
  queue.cursor(110.0f, 100.0f);
  queue.cursor(120.0f, 100.0f);
  queue.mouseButton(0, false);
  io.MousePos = ImVec2(120.0f, 100.0f); // what the backend reads: the cursor as it is now
  queue.feed(io);
  EXPECT_TRUE(io.MouseDown[0]);
  EXPECT_EQ(io.MousePos.x, 100.0f) << "the press is seen at A";
  queue.feed(io);
  EXPECT_TRUE(io.MouseDown[0]);
  EXPECT_EQ(io.MousePos.x, 120.0f) << "the drag reaches C while the button is down";
  queue.feed(io);
  EXPECT_FALSE(io.MouseDown[0]);
  EXPECT_TRUE(queue.empty());
  // With nothing queued the backend's state stands (the buttons as the queue last saw them).
  io.MousePos = ImVec2(5.0f, 6.0f);
  queue.feed(io);
  EXPECT_EQ(io.MousePos.x, 5.0f);
  EXPECT_FALSE(queue.fedEvents());
}

TEST(InputQueue, TypedTextKeepsItsOrderWithKeysWhileATextFieldHasTheKeyboard) {
  HeadlessImGui imgui;
  ImGuiIO& io = ImGui::GetIO();
  studio::InputQueue queue;
  io.WantTextInput = true;
  queue.character('a');
  queue.key(GLFW_KEY_BACKSPACE, Key::kPress);
  queue.key(GLFW_KEY_BACKSPACE, Key::kRelease);
  queue.character('b');
  queue.feed(io);
  ASSERT_EQ(io.InputQueueCharacters.Size, 1);
  EXPECT_EQ(io.InputQueueCharacters[0], 'a');
  EXPECT_FALSE(io.KeysDown[GLFW_KEY_BACKSPACE]) << "the key waits for the next frame";
  io.InputQueueCharacters.resize(0);
  queue.feed(io);
  EXPECT_TRUE(io.KeysDown[GLFW_KEY_BACKSPACE]);
  EXPECT_EQ(io.InputQueueCharacters.Size, 0) << "'b' comes after the backspace";
  queue.feed(io);
  queue.feed(io);
  ASSERT_EQ(io.InputQueueCharacters.Size, 1);
  EXPECT_EQ(io.InputQueueCharacters[0], 'b');
}

// Through the studio: taps that begin and end between two frames at 3 fps are all seen.
// The studio on the sample at 960x600 with its own config folder.
struct SampleStudio {
  test_support::ScopedConfig config;
  HeadlessImGui imgui{960.0f, 600.0f};
  render::MockRenderer renderer;
  studio::Studio app;
  explicit SampleStudio(studio::StudioOptions options = test_support::quietStudioOptions()) : app(renderer, options) {}
  bool open() { return app.openProject(test_support::writeSample(config.dir)); }
};

TEST(StudioInput, EveryTapIsSeenAtALowFrameRate) {
  SampleStudio s;
  studio::Studio& app = s.app;
  ASSERT_TRUE(s.open()) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  app.frameTick(0.3);
  auto tap = [&](std::initializer_list<int> keys) {
    for (int key : keys)
      app.input().key(key, Key::kPress);
    for (int key : keys)
      app.input().key(key, Key::kRelease);
    for (int i = 0; i < 3; ++i)
      app.frameTick(0.3);
  };
  tap({GLFW_KEY_X});
  EXPECT_TRUE(app.mirror());
  tap({GLFW_KEY_W});
  EXPECT_TRUE(app.display().wireframe);
  tap({GLFW_KEY_F1});
  EXPECT_TRUE(app.helpVisible());
  tap({GLFW_KEY_ESCAPE});
  EXPECT_FALSE(app.helpVisible());
  tap({GLFW_KEY_RIGHT});
  EXPECT_EQ(app.clock().frame(), 1);
  ASSERT_TRUE(app.addRegion("one"));
  ASSERT_TRUE(app.addRegion("two"));
  tap({GLFW_KEY_LEFT_CONTROL, GLFW_KEY_Z});
  EXPECT_EQ(app.document()->regionCount(), 5) << "one Ctrl+Z, one step";
}

// A 0.5 s hold at 3 fps is two frames longer than ImGui's key-repeat delay, but the OS did not repeat: one step.
TEST(StudioInput, HalfSecondHoldOfCtrlZUndoesOneStep) {
  SampleStudio s;
  studio::Studio& app = s.app;
  ASSERT_TRUE(s.open()) << app.error();
  app.frameTick(0.3);
  ASSERT_TRUE(app.addRegion("one"));
  ASSERT_TRUE(app.addRegion("two"));
  app.input().key(GLFW_KEY_LEFT_CONTROL, Key::kPress);
  app.input().key(GLFW_KEY_Z, Key::kPress);
  for (int i = 0; i < 3; ++i)
    app.frameTick(0.3); // 0.9 s held, no GLFW_REPEAT
  app.input().key(GLFW_KEY_Z, Key::kRelease);
  app.input().key(GLFW_KEY_LEFT_CONTROL, Key::kRelease);
  app.frameTick(0.3);
  app.frameTick(0.3);
  EXPECT_EQ(app.document()->regionCount(), 5);
  // A long hold undoes once per OS repeat.
  app.input().key(GLFW_KEY_LEFT_CONTROL, Key::kPress);
  app.input().key(GLFW_KEY_Z, Key::kPress);
  app.frameTick(0.3);
  app.input().key(GLFW_KEY_Z, Key::kRepeat);
  app.frameTick(0.3);
  app.input().key(GLFW_KEY_Z, Key::kRelease);
  app.input().key(GLFW_KEY_LEFT_CONTROL, Key::kRelease);
  app.frameTick(0.3);
  EXPECT_EQ(app.document()->regionCount(), 4);
  EXPECT_EQ(app.document()->undo.undoCount(), 0);
}

// Event-driven frames: the loop may sleep when nothing happens.
TEST(StudioIdle, WaitsWhenNothingHappensAndDrawsWhileSomethingDoes) {
  studio::StudioOptions options = test_support::quietStudioOptions();
  options.autosave_seconds = 30.0;
  SampleStudio s(options);
  studio::Studio& app = s.app;
  ASSERT_TRUE(s.open()) << app.error();
  // While the first solve runs, its progress bar moves. (The sample's solve can end before this line on a fast
  // machine: idleSeconds() is read first, so a solve still running afterwards was running while it was computed.)
  const double idle_while_solving = app.idleSeconds();
  if (app.solving()) {
    EXPECT_GT(idle_while_solving, 0.0);
    EXPECT_LE(idle_while_solving, 0.25) << "a solve runs: its progress bar moves";
  }
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  for (int i = 0; i < 6; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.idleSeconds(), studio::Studio::kIdleForever);
  // Input: draw until it settled.
  app.input().cursor(300.0f, 300.0f);
  EXPECT_EQ(app.idleSeconds(), 0.0);
  app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.idleSeconds(), 0.0) << "a few frames settle after input";
  for (int i = 0; i < 4; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.idleSeconds(), studio::Studio::kIdleForever);
  // Playing.
  app.clock().setPlaying(true);
  EXPECT_EQ(app.idleSeconds(), 0.0);
  app.clock().setPlaying(false);
  for (int i = 0; i < 4; ++i)
    app.frameTick(1.0 / 60.0);
  // Unsaved masks: wake when the autosave is due.
  ASSERT_TRUE(app.addRegion("x"));
  app.frameTick(1.0 / 60.0); // the edit re-solves
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  for (int i = 0; i < 5; ++i)
    app.frameTick(1.0 / 60.0);
  const double wait = app.idleSeconds();
  EXPECT_GT(wait, 25.0);
  EXPECT_LE(wait, 30.0);
}

std::atomic<int> g_wakes{0};

// The job sets "not running" just before it calls the handler: give it a moment (a bound against a handler that is
// never called, not a speed requirement).
bool wokenMoreThan(int count) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(test_support::kJobWaitSeconds);
  while (g_wakes.load() <= count && std::chrono::steady_clock::now() < end)
    std::this_thread::yield();
  return g_wakes.load() > count;
}

TEST(StudioIdle, AFinishedBackgroundJobWakesTheLoop) {
  SampleStudio s;
  studio::Studio& app = s.app;
  g_wakes = 0;
  studio::setUiWakeHandler([] { ++g_wakes; });
  ASSERT_TRUE(s.open()) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  EXPECT_TRUE(wokenMoreThan(0)) << "the solve's end woke the loop";
  const int after_solve = g_wakes.load();
  app.frameTick(1.0 / 60.0);
  ASSERT_TRUE(app.placeMarkers());
  ASSERT_TRUE(app.waitForPlacement(test_support::kJobWaitSeconds));
  EXPECT_TRUE(wokenMoreThan(after_solve)) << "so did the placement's";
  studio::setUiWakeHandler(nullptr);
}

} // namespace
