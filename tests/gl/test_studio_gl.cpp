// The studio with the real renderer: (a) the screenshot of the real executable shows the head with the region
// colours where the masks put them, (b) synthetic mouse drags in the UV view paint a mask, undo/redo restore it bit
// for bit, and save + reload gives the painted masks back, (c) playback advances at the take's rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <glm/glm.hpp>
#include <stb_image.h>

#include "gl_test_context.h"
#include "render/gl_renderer.h"
#include "render/mock_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

studio::StudioOptions testOptions() {
  studio::StudioOptions options;
  options.popups = false;
  return options;
}

// The studio on the GL test context, with its own headless ImGui context.
struct GlStudio {
  HeadlessImGui imgui{960.0f, 600.0f};
  render::GlRenderer renderer;
  std::unique_ptr<studio::Studio> app;
  bool init(std::string& error) {
    if (const engine::Status s = renderer.init(render::shaderDirectory()); !s) {
      error = s.text();
      return false;
    }
    app = std::make_unique<studio::Studio>(renderer, testOptions());
    return true;
  }
  void frames(int n, double seconds = 1.0 / 60.0) {
    for (int i = 0; i < n; ++i)
      app->frameTick(seconds);
  }
};

glm::vec3 pixel(const std::vector<std::uint8_t>& rgba, int width, int x, int y, int channels = 4) {
  const std::uint8_t* p = rgba.data() + (static_cast<size_t>(y) * width + x) * channels;
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

// Mean colour of a box of the image.
glm::vec3 meanColour(const std::vector<std::uint8_t>& rgba, int width, int channels, glm::vec2 centre, int half) {
  glm::vec3 sum(0.0f);
  int n = 0;
  for (int y = static_cast<int>(centre.y) - half; y <= static_cast<int>(centre.y) + half; ++y)
    for (int x = static_cast<int>(centre.x) - half; x <= static_cast<int>(centre.x) + half; ++x) {
      sum += pixel(rgba, width, x, y, channels);
      ++n;
    }
  return sum / static_cast<float>(n);
}

// The region whose colour's direction is closest to `colour` (lighting scales brightness, not hue).
int nearestRegionColour(const glm::vec3& colour, int regions) {
  int best = -1;
  float best_dot = -1.0f;
  for (int k = 0; k < regions; ++k) {
    const float d = glm::dot(glm::normalize(colour), glm::normalize(studio::regionPaletteColour(k)));
    if (d > best_dot) best_dot = d, best = k;
  }
  return best;
}

TEST(StudioScreenshot, ExecutableShowsTheHeadWithRegionColours) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  const auto png = dir / "shot.png";
  const std::string command = std::string("\"") + MOCAPBLEND_STUDIO_EXE + "\" \"" + project.string() +
                              "\" --frame 0 --size 960x600 --screenshot \"" + png.string() + "\"";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  // Where the layout puts the viewport at this size (same code, headless).
  glm::vec2 lo, hi;
  {
    HeadlessImGui imgui(960.0f, 600.0f);
    render::MockRenderer mock;
    studio::Studio layout(mock, testOptions());
    for (int i = 0; i < 2; ++i)
      layout.frameTick(1.0 / 60.0);
    lo = layout.viewportRect().min, hi = layout.viewportRect().max;
  }
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(png.string().c_str(), &width, &height, &channels, 3);
  ASSERT_NE(data, nullptr) << png;
  const std::vector<std::uint8_t> rgb(data, data + static_cast<size_t>(width) * height * 3);
  stbi_image_free(data);
  ASSERT_EQ(width, 960);
  ASSERT_EQ(height, 600);

  // The head fills the middle of the viewport: most central pixels are not the background.
  const glm::vec3 background(0.13f, 0.135f, 0.145f);
  const glm::vec2 centre = 0.5f * (lo + hi), size = hi - lo;
  int head = 0, total = 0;
  for (int y = static_cast<int>(centre.y - 0.15f * size.y); y < centre.y + 0.15f * size.y; ++y)
    for (int x = static_cast<int>(centre.x - 0.08f * size.x); x < centre.x + 0.08f * size.x; ++x) {
      head += glm::length(pixel(rgb, width, x, y, 3) - background) > 0.12f;
      ++total;
    }
  EXPECT_GT(head, total * 9 / 10) << "head pixels in the viewport centre: " << head << " of " << total;
  // The sample's masks: upper regions above the nose, "left" on the subject's left = the image's right.
  const glm::vec2 forehead_left_of_image(centre.x - 0.07f * size.x, centre.y - 0.22f * size.y);
  const glm::vec2 forehead_right_of_image(centre.x + 0.07f * size.x, centre.y - 0.22f * size.y);
  const glm::vec2 chin_left_of_image(centre.x - 0.07f * size.x, centre.y + 0.2f * size.y);
  const glm::vec2 chin_right_of_image(centre.x + 0.07f * size.x, centre.y + 0.2f * size.y);
  // Region order in the sample: left_upper, right_upper, left_lower, right_lower.
  EXPECT_EQ(nearestRegionColour(meanColour(rgb, width, 3, forehead_right_of_image, 3), 4), 0);
  EXPECT_EQ(nearestRegionColour(meanColour(rgb, width, 3, forehead_left_of_image, 3), 4), 1);
  EXPECT_EQ(nearestRegionColour(meanColour(rgb, width, 3, chin_right_of_image, 3), 4), 2);
  EXPECT_EQ(nearestRegionColour(meanColour(rgb, width, 3, chin_left_of_image, 3), 4), 3);
}

TEST(StudioScreenshot, BadProjectExitsWithTheError) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto bad = dir.write("project.json", "{\"format\": \"mocapblend-project\", \"version\": 7}");
  const auto log = dir / "stderr.txt";
  const std::string command = std::string("\"") + MOCAPBLEND_STUDIO_EXE + "\" \"" + bad.string() +
                              "\" --size 640x400 --screenshot \"" + (dir / "x.png").string() + "\" 2> \"" +
                              log.string() + "\"";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string text = test_support::readText(log);
  EXPECT_NE(text.find("mocapblend-studio: error: " + bad.string() + ": "), std::string::npos) << text;
}

// Runs `mocapblend-studio <args> --size 640x400 --screenshot DIR/x.png`; returns the exit code, stderr in `err`.
int studioScreenshot(const test_support::TempDir& dir, const std::string& args, std::string& err) {
  const auto log = dir / "stderr.txt";
  std::filesystem::remove(dir / "x.png");
  const std::string command = std::string("\"") + MOCAPBLEND_STUDIO_EXE + "\" " + args +
                              " --size 640x400 --screenshot \"" + (dir / "x.png").string() + "\" 2> \"" + log.string() +
                              "\"";
  const int status = std::system(command.c_str());
  err = test_support::readText(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StudioScreenshot, FailedSolveExitsWithTheError) {
  // the project reads, but its basis neutral range runs past the training take: the solve fails
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto file = test_support::writeSample(dir);
  engine::Project project;
  ASSERT_TRUE(engine::readProject(file, project).ok());
  project.basis_neutral.last = 100000;
  ASSERT_TRUE(engine::writeProject(file, project).ok());
  std::string err;
  EXPECT_EQ(studioScreenshot(dir, "\"" + file.string() + "\"", err), 1);
  EXPECT_NE(err.find("mocapblend-studio: error: "), std::string::npos) << err;
  EXPECT_NE(err.find("frames 0-100000 are out of range"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

TEST(StudioScreenshot, TakePicksTheTakeAndFramePastItsEndIsAnError) {
  // the training take (one frame per pose, far shorter than the performance) added to the sample's takes
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto file = test_support::writeSample(dir);
  engine::Project project;
  ASSERT_TRUE(engine::readProject(file, project).ok());
  project.takes.push_back(project.basis_neutral.take);
  ASSERT_TRUE(engine::writeProject(file, project).ok());
  const std::string quoted = "\"" + file.string() + "\"";
  std::string err;
  // frame 100 is in the performance (the first take) but past the end of the training take
  EXPECT_EQ(studioScreenshot(dir, quoted + " --frame 100", err), 0) << err;
  EXPECT_TRUE(std::filesystem::exists(dir / "x.png"));
  EXPECT_EQ(studioScreenshot(dir, quoted + " --take training.c3d --frame 100", err), 1);
  EXPECT_NE(err.find("training.c3d: --frame 100 is past the end of the take"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  EXPECT_EQ(studioScreenshot(dir, quoted + " --take training.c3d --frame 3", err), 0) << err;
  EXPECT_TRUE(std::filesystem::exists(dir / "x.png"));
  // by path too, relative to the project's folder
  EXPECT_EQ(studioScreenshot(dir, quoted + " --take takes/performance.trc --frame 599", err), 0) << err;
  EXPECT_EQ(studioScreenshot(dir, quoted + " --frame 600", err), 1);
  EXPECT_NE(err.find("--frame 600 is past the end of the take, which has 600 frames (0-599)"), std::string::npos)
      << err;
  EXPECT_EQ(studioScreenshot(dir, quoted + " --take nosuch.c3d", err), 1);
  EXPECT_NE(err.find("--take \"nosuch.c3d\": not one of the project's takes (performance.c3d, performance.trc, "
                     "training.c3d)"),
            std::string::npos)
      << err;
}

TEST(StudioGl, MarkersShowTheirRegionColourInTheViewport) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  GlStudio s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(project)) << s.app->error();
  s.app->display().show_markers = false;
  s.app->display().mask_opacity = 1.0f;
  s.frames(3);
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  s.renderer.readViewport(rgba, width, height);
  ASSERT_GT(width, 100);
  engine::Mesh::RowsX3f positions;
  ASSERT_TRUE(s.renderer.captureBlendedPositions(positions));
  const studio::Document& doc = *s.app->document();
  const glm::mat4 view_projection =
      s.app->camera().projection(static_cast<float>(width) / height) * s.app->camera().view();
  // Every marker well inside one region, seen from the front, shows that region's colour.
  int checked = 0, matched = 0;
  for (int q = 0; q < static_cast<int>(doc.marker_points.size()); ++q) {
    const auto& point = doc.marker_points[q];
    Eigen::Index region = 0;
    if (point.face < 0 || doc.marker_weights.row(q).maxCoeff(&region) < 0.95f) continue;
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
    for (int c = 0; c < 3; ++c) {
      p += point.barycentric[c] * positions.row(doc.rig.neutral.F(point.face, c)).transpose();
      n += point.barycentric[c] * doc.normals.row(doc.rig.neutral.F(point.face, c)).transpose();
    }
    if (n.z() < 0.5f * n.norm()) continue; // grazing: the neighbouring pixels may be another surface
    const glm::vec4 clip = view_projection * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
    const glm::vec2 screen((clip.x / clip.w * 0.5f + 0.5f) * width, (0.5f - clip.y / clip.w * 0.5f) * height);
    ++checked;
    matched += nearestRegionColour(meanColour(rgba, width, 4, screen, 1), doc.regionCount()) == region;
  }
  EXPECT_GE(checked, 15);
  EXPECT_GE(matched, checked * 9 / 10) << matched << " of " << checked << " markers show their region's colour";
}

TEST(StudioGl, UvDragPaintsUndoRedoAndSaveRoundTrip) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  GlStudio s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(project)) << s.app->error();
  s.frames(3);
  studio::Document& doc = *s.app->document();
  const std::vector<float> before = doc.masks.image.data;
  const Eigen::MatrixXf marker_weights_before = doc.marker_weights;

  // Drag across the lower-left quadrant of the layout (region 3, right_lower) painting region 0 at full strength.
  s.app->brush().region = 0;
  s.app->brush().strength = 1.0f;
  s.app->brush().hardness = 0.8f;
  s.app->brush().radius = 0.04f;
  for (int i = 0; i <= 10; ++i) {
    const glm::vec2 p = s.app->uvToScreen({0.30f + 0.015f * i, 0.30f});
    HeadlessImGui::mouse(p.x, p.y, true);
    s.frames(1);
  }
  HeadlessImGui::mouse(10.0f, 10.0f, false);
  s.frames(2);
  const std::vector<float> after = doc.masks.image.data;
  ASSERT_NE(after, before) << "the drag did not paint";
  EXPECT_EQ(doc.undo.undoCount(), 1) << "one stroke is one undo step";
  const int x = doc.masks.image.texelX(0.375f), y = doc.masks.image.texelY(0.30f);
  EXPECT_GT(doc.masks.image.at(0, x, y), 0.95f);
  EXPECT_NE(doc.marker_weights, marker_weights_before) << "m_k(q) follows the painted masks";
  // The GL texture followed (dirty-rect upload): the painted spot shows region 0's colour in the UV view.
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  s.renderer.readUvView(rgba, width, height);
  const glm::vec2 spot = s.app->uvToScreen({0.375f, 0.30f}) - s.app->uvViewRect().min;
  EXPECT_EQ(nearestRegionColour(meanColour(rgba, width, 4, spot, 1), doc.regionCount()), 0);

  // Ctrl+Z: bytes identical to before; Ctrl+Shift+Z: identical to after.
  ImGuiIO& io = ImGui::GetIO();
  io.KeyCtrl = true;
  HeadlessImGui::key(GLFW_KEY_Z, true);
  s.frames(1);
  HeadlessImGui::key(GLFW_KEY_Z, false);
  s.frames(1);
  EXPECT_TRUE(doc.masks.image.data == before) << "undo restores the mask exactly";
  io.KeyShift = true;
  HeadlessImGui::key(GLFW_KEY_Z, true);
  s.frames(1);
  HeadlessImGui::key(GLFW_KEY_Z, false);
  io.KeyCtrl = io.KeyShift = false;
  s.frames(1);
  EXPECT_TRUE(doc.masks.image.data == after) << "redo restores the stroke exactly";
  EXPECT_TRUE(doc.undo.isModified());

  // Save and reload: the 16-bit PNGs give the painted masks back.
  ASSERT_TRUE(s.app->save()) << s.app->error();
  EXPECT_FALSE(doc.undo.isModified());
  std::unique_ptr<studio::Document> reloaded;
  const engine::Status status = engine::openProjectSession(project, reloaded);
  ASSERT_TRUE(status.ok()) << status.text();
  ASSERT_EQ(reloaded->masks.image.data.size(), after.size());
  float worst = 0.0f;
  for (size_t i = 0; i < after.size(); ++i)
    worst = std::max(worst, std::abs(reloaded->masks.image.data[i] - after[i]));
  EXPECT_LE(worst, 1e-4f);
  EXPECT_EQ(reloaded->masks.region_names, doc.masks.region_names);
}

TEST(StudioGl, PlaybackAdvancesAtTheTakeRate) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  GlStudio s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(project)) << s.app->error();
  ASSERT_TRUE(s.app->waitForSolve(test_support::kJobWaitSeconds));
  s.frames(2, 0.0);
  ASSERT_TRUE(s.app->hasSolve());
  const double rate = s.app->clock().rate();
  ASSERT_GT(rate, 0.0);
  HeadlessImGui::key(GLFW_KEY_SPACE, true);
  s.frames(1, 0.0);
  HeadlessImGui::key(GLFW_KEY_SPACE, false);
  s.frames(1, 0.0);
  ASSERT_TRUE(s.app->clock().playing());
  // 0.5 s of injected time in 60 frames of 1/120 s.
  s.frames(60, 1.0 / 120.0);
  const int expected = static_cast<int>(std::floor(0.5 * rate + 1e-9));
  EXPECT_EQ(s.app->clock().frame(), expected);
  // The renderer got that frame's weights.
  const studio::SolveResult& solve = *s.app->solve();
  const Eigen::MatrixXf& w = s.app->frameWeights();
  for (int k = 0; k < w.rows(); ++k)
    for (int i = 0; i < w.cols(); ++i)
      EXPECT_EQ(w(k, i), solve.weights(k * solve.shape_count + i, expected));
}

} // namespace
