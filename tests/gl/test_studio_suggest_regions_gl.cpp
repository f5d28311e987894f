// "Suggest regions..." with the real renderer: while the suggestion is previewed the head shows the suggested
// regions' colours where the suggested masks put them (the document keeps its own); Cancel brings the document's
// colours back; after Accept the head shows the suggested regions as the document's.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "gl_test_context.h"
#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

struct GlStudio {
  HeadlessImGui imgui{960.0f, 600.0f};
  render::GlRenderer renderer;
  std::unique_ptr<studio::Studio> app;
  bool init(std::string& error) {
    if (const engine::Status s = renderer.init(render::shaderDirectory()); !s) {
      error = s.text();
      return false;
    }
    studio::StudioOptions options;
    options.popups = false;
    options.keep_user_state = false;
    app = std::make_unique<studio::Studio>(renderer, options);
    return true;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i)
      app->frameTick(1.0 / 60.0);
  }
};

glm::vec3 meanColour(const std::vector<std::uint8_t>& rgba, int width, glm::vec2 centre, int half) {
  glm::vec3 sum(0.0f);
  int n = 0;
  for (int y = static_cast<int>(centre.y) - half; y <= static_cast<int>(centre.y) + half; ++y)
    for (int x = static_cast<int>(centre.x) - half; x <= static_cast<int>(centre.x) + half; ++x) {
      const std::uint8_t* p = rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
      sum += glm::vec3(p[0], p[1], p[2]) / 255.0f;
      ++n;
    }
  return sum / static_cast<float>(n);
}

int nearestRegionColour(const glm::vec3& colour, int regions) {
  int best = -1;
  float best_dot = -1.0f;
  for (int k = 0; k < regions; ++k) {
    const float d = glm::dot(glm::normalize(colour), glm::normalize(studio::regionPaletteColour(k)));
    if (d > best_dot) best_dot = d, best = k;
  }
  return best;
}

struct ColourCheck {
  int checked = 0, matched = 0;
};

// The viewport at every front-facing marker that lies well inside one region of `marker_weights` (#markers by #K):
// how many show that region's palette colour.
ColourCheck markerColours(GlStudio& s, const Eigen::MatrixXf& marker_weights) {
  ColourCheck result;
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  s.renderer.readViewport(rgba, width, height);
  engine::Mesh::RowsX3f positions;
  if (width < 100 || !s.renderer.captureBlendedPositions(positions)) return result;
  const studio::Document& doc = *s.app->document();
  const glm::mat4 view_projection =
      s.app->camera().projection(static_cast<float>(width) / height) * s.app->camera().view();
  const int regions = static_cast<int>(marker_weights.cols());
  for (int q = 0; q < static_cast<int>(doc.marker_points.size()) && q < marker_weights.rows(); ++q) {
    const auto& point = doc.marker_points[q];
    Eigen::Index region = 0;
    if (point.face < 0 || marker_weights.row(q).maxCoeff(&region) < 0.95f) continue;
    Eigen::Vector3f p = Eigen::Vector3f::Zero(), n = Eigen::Vector3f::Zero();
    for (int c = 0; c < 3; ++c) {
      p += point.barycentric[c] * positions.row(doc.rig.neutral.F(point.face, c)).transpose();
      n += point.barycentric[c] * doc.normals.row(doc.rig.neutral.F(point.face, c)).transpose();
    }
    if (n.z() < 0.5f * n.norm()) continue; // grazing: the neighbouring pixels may be another surface
    const glm::vec4 clip = view_projection * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
    const glm::vec2 screen((clip.x / clip.w * 0.5f + 0.5f) * width, (0.5f - clip.y / clip.w * 0.5f) * height);
    ++result.checked;
    result.matched += nearestRegionColour(meanColour(rgba, width, screen, 1), regions) == region;
  }
  return result;
}

TEST(StudioSuggestRegionsGl, ThePreviewColoursTheHeadByTheSuggestedMasksUntilCancelOrAccept) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const auto project = test_support::writeSample(dir);
  GlStudio s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(project)) << s.app->error();
  s.app->display().show_markers = false;
  s.app->display().mask_opacity = 1.0f;
  s.frames(2);
  ASSERT_TRUE(s.app->waitForSolve(120.0));
  s.frames(2);
  const Eigen::MatrixXf document_weights = s.app->document()->marker_weights; // 4 regions

  s.app->showSuggestRegions();
  ASSERT_TRUE(s.app->suggestRegions(6, engine::SideSplit::automatic, 0.08)) << s.app->regionSuggestionError();
  ASSERT_TRUE(s.app->waitForRegionSuggestion(120.0));
  s.frames(3);
  ASSERT_NE(s.app->regionSuggestion(), nullptr) << s.app->regionSuggestionError();
  const Eigen::MatrixXf suggested_weights = s.app->regionSuggestion()->marker_weights;
  ASSERT_EQ(suggested_weights.cols(), 6);
  const ColourCheck preview = markerColours(s, suggested_weights);
  EXPECT_GE(preview.checked, 6); // (6 feathered regions: fewer markers sit well inside one)
  EXPECT_GE(preview.matched, preview.checked * 9 / 10)
      << preview.matched << " of " << preview.checked << " markers show their suggested region's colour";
  EXPECT_EQ(s.app->document()->regionCount(), 4); // only the view changed

  s.app->cancelRegionSuggestion();
  s.frames(3);
  const ColourCheck cancelled = markerColours(s, document_weights);
  EXPECT_GE(cancelled.checked, 10);
  EXPECT_GE(cancelled.matched, cancelled.checked * 9 / 10)
      << cancelled.matched << " of " << cancelled.checked << " markers show their own region's colour after Cancel";

  s.app->showSuggestRegions();
  ASSERT_TRUE(s.app->suggestRegions(6, engine::SideSplit::automatic, 0.08));
  ASSERT_TRUE(s.app->waitForRegionSuggestion(120.0));
  s.frames(2);
  ASSERT_TRUE(s.app->acceptRegionSuggestion());
  s.frames(2);
  ASSERT_TRUE(s.app->waitForSolve(120.0));
  s.frames(3);
  ASSERT_EQ(s.app->document()->regionCount(), 6);
  const ColourCheck accepted = markerColours(s, s.app->document()->marker_weights);
  EXPECT_GE(accepted.checked, 6);
  EXPECT_GE(accepted.matched, accepted.checked * 9 / 10)
      << accepted.matched << " of " << accepted.checked << " markers show their accepted region's colour";
}

} // namespace
