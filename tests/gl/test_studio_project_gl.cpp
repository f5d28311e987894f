// Project handling in a real window: the drop callback the studio installs on its GLFW window opens the dropped
// project at the next frame and the GL renderer draws it; with unsaved changes a drop or a window close goes through
// the unsaved-changes guard. glfwPollEvents cannot fake a drop, so the test calls the installed callback itself.
#include <gtest/gtest.h>

#include <cstdlib>
#include <glm/glm.hpp>
#include <unistd.h>

#include "gl_test_context.h"
#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"
#include "window_callbacks.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;
namespace fs = std::filesystem;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("gl"));

TEST(StudioWindowGl, DroppedProjectOpensOnTheNextFrameAndCloseIsGuarded) {
  MOCAPBLEND_REQUIRE_GL();
  ScopedConfig config;
  const fs::path a = test_support::writeSample(config.dir);
  engine::SampleProjectSummary summary;
  ASSERT_TRUE(engine::writeSampleProject(config.dir / "second", &summary).ok());
  const fs::path b = summary.project;
  std::string why;
  GLFWwindow* window = test_support::glTestWindow(why);
  ASSERT_NE(window, nullptr) << why;

  HeadlessImGui imgui(960.0f, 600.0f);
  render::GlRenderer renderer;
  const engine::Status shaders = renderer.init(render::shaderDirectory());
  ASSERT_TRUE(shaders.ok()) << shaders.text();
  studio::StudioOptions options;
  options.popups = false;
  studio::Studio app(renderer, options);
  studio::installWindowCallbacks(window, &app);
  // What GLFW will call on a drop and on close is the studio's handler.
  const GLFWdropfun installed_drop = glfwSetDropCallback(window, nullptr);
  glfwSetDropCallback(window, installed_drop);
  EXPECT_EQ(installed_drop, &studio::onFileDrop);
  const GLFWwindowclosefun installed_close = glfwSetWindowCloseCallback(window, nullptr);
  glfwSetWindowCloseCallback(window, installed_close);
  EXPECT_EQ(installed_close, &studio::onWindowClose);
  app.frameTick(1.0 / 60.0);

  // Drop two files: the first opens at the next frame (not inside the callback), the second is ignored.
  const std::string a_text = a.string();
  const char* dropped[] = {a_text.c_str(), "/not/opened.json"};
  installed_drop(window, 2, dropped);
  EXPECT_EQ(app.document(), nullptr);
  app.frameTick(1.0 / 60.0);
  ASSERT_NE(app.document(), nullptr) << app.error();
  EXPECT_EQ(app.document()->project.file, a);
  for (int i = 0; i < 3; ++i)
    app.frameTick(1.0 / 60.0);
  // The GL viewport shows the head: most pixels in its centre are not the background.
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  renderer.readViewport(rgba, width, height);
  ASSERT_GT(width, 100);
  ASSERT_GT(height, 100);
  int head = 0, total = 0;
  const glm::vec3 background(0.13f, 0.135f, 0.145f);
  for (int y = height * 2 / 5; y < height * 3 / 5; ++y)
    for (int x = width * 9 / 20; x < width * 11 / 20; ++x) {
      const std::uint8_t* p = rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
      head += glm::length(glm::vec3(p[0], p[1], p[2]) / 255.0f - background) > 0.12f;
      ++total;
    }
  EXPECT_GT(head, total * 9 / 10) << head << " of " << total;
  EXPECT_EQ(app.recentProjects().entries().front(), a);

  // A bad file dropped: the error names it, nothing crashes.
  const fs::path bad = config.dir.write("bad.json", "[1, 2");
  const std::string bad_text = bad.string();
  const char* bad_drop[] = {bad_text.c_str()};
  installed_drop(window, 1, bad_drop);
  app.frameTick(1.0 / 60.0);
  EXPECT_NE(app.error().find(bad_text), std::string::npos) << app.error();
  ASSERT_TRUE(app.openProject(a)) << app.error();
  app.frameTick(1.0 / 60.0);

  // Unsaved changes: a drop asks first; Discard opens the dropped project.
  ASSERT_TRUE(app.addRegion("nose"));
  const std::string b_text = b.string();
  const char* second[] = {b_text.c_str()};
  installed_drop(window, 1, second);
  app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.pendingGuard(), studio::GuardAction::kOpen);
  EXPECT_EQ(app.document()->project.file, a);
  app.resolveGuard(studio::GuardChoice::kDiscard);
  app.frameTick(1.0 / 60.0);
  EXPECT_EQ(app.document()->project.file, b);

  // Closing the window with unsaved changes keeps it open and asks; Cancel, then Discard quits.
  ASSERT_TRUE(app.addRegion("jaw"));
  installed_close(window);
  EXPECT_FALSE(glfwWindowShouldClose(window));
  EXPECT_EQ(app.pendingGuard(), studio::GuardAction::kQuit);
  EXPECT_FALSE(app.quitRequested());
  app.resolveGuard(studio::GuardChoice::kCancel);
  EXPECT_FALSE(app.quitRequested());
  installed_close(window);
  app.resolveGuard(studio::GuardChoice::kDiscard);
  EXPECT_TRUE(app.quitRequested());
  studio::installWindowCallbacks(window, nullptr);
}

} // namespace
