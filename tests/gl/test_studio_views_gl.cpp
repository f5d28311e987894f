// The studio's 3D-view features with the real renderer in an OpenGL 3.3 window: painting on the mesh changes the
// mask (and the GPU texture shows it on the head), and the side-by-side view renders the global solve left and the
// localized solve right, differing where the one-sided expression is and agreeing where nothing moves.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

#include "engine/solve/localized_blend.h"
#include "gl_test_context.h"
#include "render/gl_renderer.h"
#include "render/shader_directory.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

struct GlApp {
  HeadlessImGui imgui{960.0f, 600.0f};
  render::GlRenderer renderer;
  std::unique_ptr<studio::Studio> app;
  bool init(std::string& error) {
    if (!renderer.init(render::shaderDirectory(), &error)) return false;
    studio::StudioOptions options;
    options.popups = false;
    options.autosave_seconds = 0.0;
    app = std::make_unique<studio::Studio>(renderer, options);
    return true;
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i)
      app->frameTick(1.0 / 60.0);
  }
};

glm::vec3 pixel(const std::vector<std::uint8_t>& rgba, int width, int x, int y) {
  const std::uint8_t* p = rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

// Model point -> pixel of a pane of the rendered viewport image (row 0 = top).
glm::vec2 toPixel(const glm::mat4& vp, const Eigen::Vector3f& p, float x0, float w, float h) {
  const glm::vec4 clip = vp * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
  return glm::vec2(x0 + (clip.x / clip.w * 0.5f + 0.5f) * w, (0.5f - clip.y / clip.w * 0.5f) * h);
}

TEST(StudioViewsGl, PaintingOnTheMeshChangesTheMaskAndTheHead) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  GlApp s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(test_support::writeSample(dir))) << s.app->error();
  s.app->display().show_markers = false;
  s.app->display().mask_opacity = 1.0f;
  s.frames(3);
  studio::Document& doc = *s.app->document();
  // A front vertex of the right-lower region (UV near (0.38, 0.3)), seen through the GPU's own blend.
  engine::Mesh::RowsX3f positions;
  ASSERT_TRUE(s.renderer.captureBlendedPositions(positions));
  int v = -1;
  float best = 1e9f;
  for (int i = 0; i < doc.rig.vertexCount(); ++i) {
    if (!doc.sampling.paintable[i] || doc.normals(i, 2) < 0.9f) continue;
    const float d = (doc.sampling.uv.row(i).transpose() - Eigen::Vector2f(0.38f, 0.3f)).norm();
    if (d < best) best = d, v = i;
  }
  ASSERT_GE(v, 0);
  const studio::ScreenRect r = s.app->viewportRect();
  const glm::mat4 vp = s.app->camera().projection(r.size().x / r.size().y) * s.app->camera().view();
  const glm::vec2 local = toPixel(vp, positions.row(v).transpose(), 0.0f, r.size().x, r.size().y);
  const glm::vec2 screen = r.min + local;
  const Eigen::Vector2f uv = doc.sampling.uv.row(v).transpose();
  const int x = doc.masks.image.texelX(uv.x()), y = doc.masks.image.texelY(uv.y());
  ASSERT_LT(doc.masks.image.at(0, x, y), 0.2f);

  s.app->brush().region = 0;
  s.app->brush().strength = 1.0f;
  s.app->brush().hardness = 0.8f;
  s.app->brush().radius = 0.04f;
  for (int i = 0; i <= 5; ++i) {
    HeadlessImGui::mouse(screen.x + i, screen.y, true);
    s.frames(1);
  }
  HeadlessImGui::mouse(10.0f, 10.0f, false);
  s.frames(3);
  EXPECT_GT(doc.masks.image.at(0, x, y), 0.9f) << "the mask changed under the cursor";
  EXPECT_EQ(doc.undo.undoCount(), 1);
  // The head now shows region 0's colour there (the GL texture got the dirty rect).
  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  s.renderer.readViewport(rgba, width, height);
  glm::vec3 mean(0.0f);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      mean += pixel(rgba, width, static_cast<int>(local.x) + dx, static_cast<int>(local.y) + dy) / 9.0f;
  int nearest = -1;
  float best_dot = -1.0f;
  for (int k = 0; k < doc.regionCount(); ++k) {
    const float d = glm::dot(glm::normalize(mean), glm::normalize(studio::regionPaletteColour(k)));
    if (d > best_dot) best_dot = d, nearest = k;
  }
  EXPECT_EQ(nearest, 0) << "pixel colour " << mean.r << " " << mean.g << " " << mean.b;
}

TEST(StudioViewsGl, SideBySideHalvesDifferWhereTheExpressionIsOneSided) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  GlApp s;
  std::string error;
  ASSERT_TRUE(s.init(error)) << error;
  ASSERT_TRUE(s.app->openProject(test_support::writeSample(dir))) << s.app->error();
  s.app->display().show_markers = false;
  s.app->display().mask_opacity = 0.0f; // shading only: the halves differ by shape, not by colour
  s.app->display().side_by_side = true;
  s.frames(2);
  ASSERT_TRUE(s.app->waitForSolve(test_support::kJobWaitSeconds));
  ASSERT_TRUE(s.app->waitForCompareSolve(test_support::kJobWaitSeconds));
  s.frames(2);
  ASSERT_TRUE(s.app->hasSolve());
  ASSERT_TRUE(s.app->hasCompareSolve());
  studio::Document& doc = *s.app->document();
  // The frame where localized and global blends differ most (a one-sided expression), found on the CPU.
  engine::LocalizedBlend blend(doc.rig, doc.vertex_weights, 1);
  engine::Mesh::RowsX3f local(doc.rig.vertexCount(), 3), global(doc.rig.vertexCount(), 3);
  int frame = 0, moved = -1;
  float most = 0.0f;
  for (int f = 0; f < s.app->clock().frameCount(); f += 15) {
    s.app->clock().seek(f);
    s.frames(1);
    blend.evaluate(s.app->frameWeights(), local);
    blend.evaluate(s.app->compareFrameWeights(), global);
    for (int v = 0; v < doc.rig.vertexCount(); ++v) {
      if (!doc.sampling.paintable[v] || doc.normals(v, 2) < 0.8f) continue;
      const float d = (local.row(v) - global.row(v)).norm();
      if (d > most) most = d, frame = f, moved = v;
    }
  }
  ASSERT_GT(most, 0.1f) << "the sample's performance has one-sided expressions (cm)";
  s.app->clock().seek(frame);
  s.frames(3);
  blend.evaluate(s.app->frameWeights(), local);
  blend.evaluate(s.app->compareFrameWeights(), global);
  // A front vertex that does not move in either solve (the top of the forehead).
  int still = -1;
  float least = 1e9f;
  for (int v = 0; v < doc.rig.vertexCount(); ++v) {
    if (!doc.sampling.paintable[v] || doc.normals(v, 2) < 0.8f) continue;
    const float d =
        (local.row(v) - doc.rig.neutral.V.row(v)).norm() + (global.row(v) - doc.rig.neutral.V.row(v)).norm();
    if (doc.sampling.uv(v, 1) > 0.75f && d < least) least = d, still = v;
  }
  ASSERT_GE(still, 0);

  std::vector<std::uint8_t> rgba;
  int width = 0, height = 0;
  s.renderer.readViewport(rgba, width, height);
  const int half = width / 2;
  const glm::mat4 vp = s.app->camera().projection(static_cast<float>(half) / height) * s.app->camera().view();
  // Mean |left - right| over a box around a point of the (shared-camera) pane image.
  auto paneDifference = [&](const Eigen::Vector3f& p) {
    const glm::vec2 at = toPixel(vp, p, 0.0f, static_cast<float>(half), static_cast<float>(height));
    float sum = 0.0f;
    int n = 0;
    for (int dy = -6; dy <= 6; ++dy)
      for (int dx = -6; dx <= 6; ++dx) {
        const int x = static_cast<int>(at.x) + dx, y = static_cast<int>(at.y) + dy;
        if (x < 0 || x >= half || y < 0 || y >= height) continue;
        sum += glm::length(pixel(rgba, width, x, y) - pixel(rgba, width, x + half, y));
        ++n;
      }
    return n > 0 ? sum / n : 0.0f;
  };
  const float at_expression = paneDifference(0.5f * (local.row(moved) + global.row(moved)).transpose());
  const float at_still = paneDifference(doc.rig.neutral.V.row(still).transpose());
  EXPECT_GT(at_expression, 0.02f) << "frame " << frame << ": the halves differ at vertex " << moved;
  EXPECT_LT(at_still, 0.25f * at_expression) << "and agree where nothing moves (vertex " << still << ")";
}

} // namespace
