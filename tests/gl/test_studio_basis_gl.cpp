// The studio's basis tools in the real window: the head-marker fit strip under the timeline's scrub bar, with its
// threshold line, in a screenshot of the real executable; and a project without basis poses opening in it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <glm/glm.hpp>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include "gl_test_context.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

studio::StudioOptions testOptions() {
  studio::StudioOptions options;
  options.popups = false;
  options.keep_user_state = false;
  return options;
}

TEST(StudioBasisScreenshot, TimelineShowsTheHeadFitCurveAndItsThreshold) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  const auto png = dir / "shot.png";
  const std::string command = std::string("\"") + MOCAPBLEND_STUDIO_EXE + "\" \"" + project.string() +
                              "\" --frame 0 --size 960x600 --screenshot \"" + png.string() + "\"";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  // Where the layout puts the strip at this size (same code, headless): the last 18 pixels of the timeline.
  ImRect strip;
  {
    HeadlessImGui imgui(960.0f, 600.0f);
    render::MockRenderer mock;
    studio::Studio layout(mock, testOptions());
    ASSERT_TRUE(layout.openProject(project)) << layout.error();
    ASSERT_TRUE(layout.waitForSolve(test_support::kJobWaitSeconds));
    for (int i = 0; i < 3; ++i)
      layout.frameTick(1.0 / 60.0);
    ASSERT_FALSE(layout.headFit().empty());
    ImGuiWindow* timeline = ImGui::FindWindowByName("Timeline");
    ASSERT_NE(timeline, nullptr);
    const float bottom = timeline->Pos.y + timeline->Size.y - timeline->WindowPadding.y;
    strip = ImRect(ImVec2(timeline->ContentRegionRect.Min.x, bottom - 18.0f),
                   ImVec2(timeline->ContentRegionRect.Max.x, bottom));
  }
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(png.string().c_str(), &width, &height, &channels, 3);
  ASSERT_NE(data, nullptr) << png;
  const std::vector<std::uint8_t> rgb(data, data + static_cast<size_t>(width) * height * 3);
  stbi_image_free(data);
  ASSERT_EQ(width, 960);
  ASSERT_EQ(height, 600);
  // The threshold line (red) across the strip and the curve (light blue) in it.
  int red = 0, blue = 0, total = 0;
  for (int y = static_cast<int>(strip.Min.y) + 1; y < static_cast<int>(strip.Max.y) - 1; ++y)
    for (int x = static_cast<int>(strip.Min.x) + 4; x < static_cast<int>(strip.Max.x) - 4; ++x) {
      const std::uint8_t* p = rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      const glm::vec3 c = glm::vec3(p[0], p[1], p[2]) / 255.0f;
      red += c.r > 0.5f && c.g < 0.45f && c.b < 0.4f;
      blue += c.b > 0.5f && c.g > 0.45f && c.r < 0.6f;
      ++total;
    }
  const int strip_width = static_cast<int>(strip.GetWidth()) - 8;
  EXPECT_GT(red, strip_width / 2) << "threshold line pixels: " << red << " of " << total;
  EXPECT_GT(blue, strip_width / 4) << "head-fit curve pixels: " << blue << " of " << total;
}

TEST(StudioBasisScreenshot, ProjectWithoutBasisPosesOpensButTheScreenshotSaysWhyItCannotSolve) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto sample = test_support::writeSample(dir);
  nlohmann::json json = nlohmann::json::parse(test_support::readText(sample));
  json["basis"].erase("shapes");
  const auto project = sample.parent_path() / "no_shapes.json";
  std::ofstream(project) << json.dump(2);
  const auto png = dir / "shot.png";
  const auto log = dir / "stderr.txt";
  const std::string command = std::string("\"") + MOCAPBLEND_STUDIO_EXE + "\" \"" + project.string() +
                              "\" --size 960x600 --screenshot \"" + png.string() + "\" 2> \"" + log.string() + "\"";
  const int code = std::system(command.c_str());
  EXPECT_NE(code, 0) << "a screenshot of an unsolvable take is an error";
  EXPECT_NE(test_support::readText(log).find("no solve until every shape has a basis pose"), std::string::npos)
      << test_support::readText(log);
}

} // namespace
