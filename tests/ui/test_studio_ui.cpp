// The studio's panels for N frames on a headless ImGui context with the mock renderer: the frame path (dirty flags,
// uploads, layout, shortcuts) runs without a window. Popups are off; ImGui's asserts stay on (-UNDEBUG), so a
// Begin/End mismatch or an ID stack error fails the test.
#include <gtest/gtest.h>

#include <cmath>

#include "playback_clock.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

studio::StudioOptions testOptions() {
  studio::StudioOptions options;
  options.popups = false;
  return options;
}

TEST(StudioUi, RunsFramesWithoutAProject) {
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  for (int i = 0; i < 5; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(renderer.rig_calls, 0);
  EXPECT_EQ(renderer.viewport_calls, 0) << "nothing to draw without a project";
  EXPECT_TRUE(app.viewportRect().valid());
  EXPECT_TRUE(app.error().empty());
}

TEST(StudioUi, BadProjectShowsTheErrorAndDoesNotCrash) {
  test_support::TempDir dir;
  const auto bad = dir.write("broken/project.json", "{ \"format\": \"mocapblend-project\", ");
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  EXPECT_FALSE(app.openProject(bad));
  EXPECT_NE(app.error().find(bad.string()), std::string::npos) << app.error();
  EXPECT_NE(app.error().find("JSON"), std::string::npos) << app.error();
  for (int i = 0; i < 3; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.document(), nullptr);
  // A missing file names the file too.
  EXPECT_FALSE(app.openProject(dir / "nope.json"));
  EXPECT_NE(app.error().find("nope.json"), std::string::npos) << app.error();
}

TEST(StudioUi, SampleFramePathUploadsOnlyWhatChanged) {
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  const studio::Document& doc = *app.document();
  for (int i = 0; i < 10; ++i)
    app.frameTick(1.0 / 60.0);
  // The rig, r_k(v) and the whole mask go up once; the views render every frame.
  EXPECT_EQ(renderer.rig_calls, 1);
  EXPECT_EQ(renderer.vertex_count, doc.rig.vertexCount());
  EXPECT_EQ(renderer.region_weight_calls, 1);
  EXPECT_EQ(renderer.mask_calls, 1);
  EXPECT_EQ(renderer.mask_texels_uploaded, static_cast<long long>(doc.masks.width()) * doc.masks.height());
  EXPECT_EQ(renderer.last_region_weights.rows(), doc.rig.vertexCount());
  EXPECT_EQ(renderer.last_region_weights.cols(), doc.regionCount());
  EXPECT_GE(renderer.viewport_calls, 9);
  EXPECT_GE(renderer.uv_view_calls, 8);
  EXPECT_EQ(renderer.last_styles.size(), static_cast<size_t>(doc.regionCount()));
  EXPECT_EQ(renderer.marker_count, doc.project.face_markers.size());

  // The solve lands on a later frame; the renderer then gets that frame's #K by #S weights.
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  app.frameTick(1.0 / 60.0);
  ASSERT_TRUE(app.hasSolve()) << (app.solve() ? app.solve()->status.text() : "no result");
  const studio::SolveResult& solve = *app.solve();
  EXPECT_EQ(solve.frame_count, app.clock().frameCount());
  EXPECT_DOUBLE_EQ(solve.rate, app.clock().rate());
  app.clock().seek(200);
  app.frameTick(1.0 / 60.0);
  ASSERT_EQ(renderer.last_frame_weights.rows(), doc.regionCount());
  ASSERT_EQ(renderer.last_frame_weights.cols(), doc.rig.shapeCount());
  for (int k = 0; k < doc.regionCount(); ++k)
    for (int i = 0; i < doc.rig.shapeCount(); ++i)
      EXPECT_EQ(renderer.last_frame_weights(k, i), solve.weights(k * solve.shape_count + i, 200));
  EXPECT_GT(renderer.last_frame_weights.maxCoeff(), 0.05f) << "frame 200 of the performance is not neutral";
}

TEST(StudioUi, ShortcutsToggleHelpAndStepFrames) {
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  app.frameTick(1.0 / 60.0);
  auto press = [&](int key) {
    HeadlessImGui::key(key, true);
    app.frameTick(1.0 / 60.0);
    HeadlessImGui::key(key, false);
    app.frameTick(1.0 / 60.0);
  };
  EXPECT_FALSE(app.helpVisible());
  press(GLFW_KEY_F1);
  EXPECT_TRUE(app.helpVisible());
  for (int i = 0; i < 3; ++i)
    app.frameTick(1.0 / 60.0); // the help overlay draws
  press(GLFW_KEY_F1);
  EXPECT_FALSE(app.helpVisible());
  press(GLFW_KEY_RIGHT);
  press(GLFW_KEY_RIGHT);
  EXPECT_EQ(app.clock().frame(), 2);
  press(GLFW_KEY_LEFT);
  EXPECT_EQ(app.clock().frame(), 1);
  press(GLFW_KEY_SPACE);
  EXPECT_TRUE(app.clock().playing());
  press(GLFW_KEY_SPACE);
  EXPECT_FALSE(app.clock().playing());
  press(GLFW_KEY_E);
  EXPECT_EQ(app.brush().mode, engine::BrushMode::kErase);
  press(GLFW_KEY_X);
  EXPECT_TRUE(app.mirror());
}

TEST(PlaybackClock, PlaysAtTheTakeRateWithAnInjectedClock) {
  studio::PlaybackClock clock;
  clock.setTake(60.0, 100);
  clock.setPlaying(true);
  for (int i = 0; i < 90; ++i)
    clock.advance(1.0 / 120.0); // 0.75 s
  EXPECT_EQ(clock.frame(), 45);
  clock.speed = 2.0;
  for (int i = 0; i < 30; ++i)
    clock.advance(1.0 / 120.0); // +0.25 s at 2x = +0.5 s of take
  EXPECT_EQ(clock.frame(), 75);
  clock.speed = 1.0;
  clock.advance(0.5); // 1.75 s, past the end of 100 frames at 60 fps (1.667 s): wraps to 0.0833 s
  EXPECT_EQ(clock.frame(), 5);
  clock.loop = false;
  clock.advance(10.0);
  EXPECT_EQ(clock.frame(), 99);
  EXPECT_FALSE(clock.playing());
  clock.step(-1);
  EXPECT_EQ(clock.frame(), 98);
  clock.seek(1000);
  EXPECT_EQ(clock.frame(), 99);
}

} // namespace

namespace {

TEST(StudioUi, RegionEditsAreUndoableAndReachTheRenderer) {
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  app.frameTick(1.0 / 60.0);
  studio::Document& doc = *app.document();
  const std::vector<float> before = doc.masks.image.data;
  const auto names = doc.masks.region_names;

  ASSERT_TRUE(app.addRegion("nose"));
  app.frameTick(1.0 / 60.0);
  EXPECT_EQ(doc.regionCount(), 5);
  EXPECT_EQ(doc.masks.region_names.back(), "nose");
  EXPECT_EQ(renderer.mask_regions, 5) << "the texture was reallocated";
  EXPECT_EQ(renderer.last_region_weights.cols(), 5);
  EXPECT_EQ(renderer.last_styles.size(), 5u);
  EXPECT_EQ(doc.marker_weights.cols(), 5);

  EXPECT_FALSE(app.renameRegion(0, "nose")) << "duplicate names are refused";
  EXPECT_FALSE(app.renameRegion(0, "a/b")) << "names become file names";
  ASSERT_TRUE(app.renameRegion(0, "brow_L"));
  ASSERT_TRUE(app.removeRegion(1));
  for (int i = 0; i < 3; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(doc.masks.region_names, (std::vector<std::string>{"brow_L", "left_lower", "right_lower", "nose"}));
  EXPECT_EQ(renderer.last_styles.size(), 4u);

  // Three undo steps back to the file's regions, bit for bit.
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(doc.undo.undo());
  for (int i = 0; i < 2; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_EQ(doc.masks.region_names, names);
  EXPECT_TRUE(doc.masks.image.data == before);
  EXPECT_EQ(renderer.mask_regions, 4);
  // The re-solve after the edits used the live regions.
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  app.frameTick(1.0 / 60.0);
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();
  EXPECT_EQ(app.solve()->region_count, 4);
}

} // namespace
