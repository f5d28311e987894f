// The studio's views with synthetic input on the headless ImGui context and the mock renderer: painting on the 3D
// mesh lands at the UV of the surface under the cursor, marker drags move a marker's UV and undo, the cell view's
// hover reports m_k(q), side by side splits the view with the global solve, the live re-solve while painting, and
// the residual heat.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "engine/solve/frame_resolve.h"
#include "engine/solve/localized_blend.h"
#include "engine/solve/marker_residuals.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;

studio::StudioOptions testOptions() {
  studio::StudioOptions options;
  options.popups = false;
  options.autosave_seconds = 0.0;
  return options;
}

struct App {
  test_support::TempDir dir;
  HeadlessImGui imgui{960.0f, 600.0f};
  render::MockRenderer renderer;
  studio::Studio app{renderer, testOptions()};
  void open(bool wait = true) {
    ASSERT_TRUE(app.openProject(test_support::writeSample(dir))) << app.error();
    if (wait) {
      ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
    }
    frames(3);
    if (wait) {
      ASSERT_TRUE(app.hasSolve());
    }
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i)
      app.frameTick(1.0 / 60.0);
  }
  studio::Document& doc() { return *app.document(); }
};

// Screen position of a model-space point in the 3D view (the whole view, not side by side).
glm::vec2 project(studio::Studio& app, const Eigen::Vector3f& p) {
  const studio::ScreenRect r = app.viewportRect();
  const glm::mat4 vp = app.camera().projection(r.size().x / r.size().y) * app.camera().view();
  const glm::vec4 clip = vp * glm::vec4(p.x(), p.y(), p.z(), 1.0f);
  return r.min + glm::vec2((clip.x / clip.w * 0.5f + 0.5f) * r.size().x, (0.5f - clip.y / clip.w * 0.5f) * r.size().y);
}

// A front-facing paintable vertex whose UV is nearest `uv`, on the blend of the current frame weights.
int frontVertexNear(studio::Document& doc, const Eigen::Vector2f& uv) {
  int best = -1;
  float best_d = 1e9f;
  for (int v = 0; v < doc.rig.vertexCount(); ++v) {
    if (!doc.sampling.paintable[v] || doc.normals(v, 2) < 0.9f) continue;
    const float d = (doc.sampling.uv.row(v).transpose() - uv).norm();
    if (d < best_d) best_d = d, best = v;
  }
  return best;
}

Eigen::Vector3f blendedVertex(studio::Studio& app, int v) {
  studio::Document& doc = *app.document();
  engine::LocalizedBlend blend(doc.rig, doc.vertex_weights, 1);
  engine::Mesh::RowsX3f out(doc.rig.vertexCount(), 3);
  blend.evaluate(app.frameWeights(), out);
  return out.row(v).transpose();
}

TEST(StudioViews, DragOnTheMeshPaintsAtTheSurfaceUv) {
  App a;
  a.open();
  studio::Document& doc = a.doc();
  a.app.clock().seek(200); // a one-sided expression: the surface is not the neutral
  a.frames(2);
  // A vertex in the right-lower region (u < 0.5, below the nose), painted with region 0.
  const int v = frontVertexNear(doc, Eigen::Vector2f(0.38f, 0.3f));
  ASSERT_GE(v, 0);
  const Eigen::Vector2f uv = doc.sampling.uv.row(v).transpose();
  const glm::vec2 p = project(a.app, blendedVertex(a.app, v));
  const auto hit = a.app.viewportSurfaceUv(p);
  ASSERT_TRUE(hit.has_value()) << "the front of the face is paintable";
  EXPECT_LT(glm::length(*hit - glm::vec2(uv.x(), uv.y())), 2e-3f) << "ray cast UV vs the vertex's UV";
  // Off the head: no UV.
  EXPECT_FALSE(a.app.viewportSurfaceUv(a.app.viewportRect().min + glm::vec2(3.0f)).has_value());

  const int x = doc.masks.image.texelX(uv.x()), y = doc.masks.image.texelY(uv.y());
  ASSERT_LT(doc.masks.image.at(0, x, y), 0.2f);
  const std::vector<float> before = doc.masks.image.data;
  const float yaw = a.app.camera().yaw;
  a.app.brush().region = 0;
  a.app.brush().strength = 1.0f;
  a.app.brush().hardness = 0.8f;
  a.app.brush().radius = 0.03f;
  for (int i = 0; i <= 6; ++i) {
    HeadlessImGui::mouse(p.x + static_cast<float>(i), p.y, true);
    a.frames(1);
  }
  HeadlessImGui::mouse(p.x + 6.0f, p.y, false);
  a.frames(2);
  EXPECT_GT(doc.masks.image.at(0, x, y), 0.9f) << "painted where the cursor met the surface";
  EXPECT_EQ(doc.undo.undoCount(), 1) << "one stroke, one undo step";
  EXPECT_FLOAT_EQ(a.app.camera().yaw, yaw) << "a plain LMB drag on the head paints, it does not orbit";
  // The far side of the face (mirror off) is untouched.
  const int mx = doc.masks.image.texelX(1.0f - uv.x());
  EXPECT_EQ(doc.masks.image.at(0, mx, y), before[static_cast<size_t>(y) * doc.masks.width() + mx]);

  // Alt+drag orbits and does not paint.
  ImGuiIO& io = ImGui::GetIO();
  const std::vector<float> painted = doc.masks.image.data;
  io.KeyAlt = true;
  for (int i = 0; i <= 5; ++i) {
    HeadlessImGui::mouse(p.x + 10.0f * i, p.y, true);
    a.frames(1);
  }
  HeadlessImGui::mouse(p.x, p.y, false);
  a.frames(1);
  io.KeyAlt = false;
  a.frames(1);
  EXPECT_NE(a.app.camera().yaw, yaw);
  EXPECT_TRUE(doc.masks.image.data == painted);
  EXPECT_EQ(doc.undo.undoCount(), 1);

  // Undo restores the mask exactly.
  ASSERT_TRUE(doc.undo.undo());
  a.frames(1);
  EXPECT_TRUE(doc.masks.image.data == before);
}

TEST(StudioViews, MarkerDragMovesTheUvAndUndoes) {
  App a;
  a.open();
  studio::Document& doc = a.doc();
  // A marker inside the layout, away from its border.
  const int q = test_support::interiorMarker(doc);
  ASSERT_GE(q, 0);
  const std::string name = doc.project.face_markers[q];
  const Eigen::Vector2d start = doc.project.marker_uv.at(name);
  const glm::vec2 p = a.app.uvToScreen({static_cast<float>(start.x()), static_cast<float>(start.y())});
  const std::vector<float> masks_before = doc.masks.image.data;
  a.app.display().drag_markers = true; // the marker tool (off, the stroke paints: test_studio_regressions.cpp)
  HeadlessImGui::mouse(p.x, p.y, true);
  a.frames(1);
  EXPECT_EQ(a.app.draggedMarker(), q);
  for (int i = 1; i <= 8; ++i) {
    HeadlessImGui::mouse(p.x + 2.0f * i, p.y, true);
    a.frames(1);
  }
  HeadlessImGui::mouse(p.x + 16.0f, p.y, false);
  a.frames(3);
  EXPECT_EQ(a.app.draggedMarker(), -1);
  const Eigen::Vector2d moved = doc.project.marker_uv.at(name);
  const double expected_du = 16.0 / (a.app.uvToScreen({1.0f, 0.0f}).x - a.app.uvToScreen({0.0f, 0.0f}).x);
  EXPECT_NEAR(moved.x() - start.x(), expected_du, 1e-4);
  EXPECT_NEAR(moved.y(), start.y(), 1e-6);
  EXPECT_TRUE(doc.masks.image.data == masks_before) << "dragging a marker does not paint";
  EXPECT_EQ(doc.undo.undoCount(), 1);
  EXPECT_TRUE(doc.undo.isModified()) << "Save must write the new UV";
  // The derived data followed: the UV, the marker's own cell at its new place, and a re-solve.
  EXPECT_NEAR(doc.marker_uv(q, 0), moved.x(), 1e-6);
  EXPECT_EQ(doc.cells.at(doc.masks.image.texelX(static_cast<float>(moved.x())),
                         doc.masks.image.texelY(static_cast<float>(moved.y()))),
            q);

  // Ctrl+Z puts it back exactly.
  ImGuiIO& io = ImGui::GetIO();
  io.KeyCtrl = true;
  HeadlessImGui::key(GLFW_KEY_Z, true);
  a.frames(1);
  HeadlessImGui::key(GLFW_KEY_Z, false);
  io.KeyCtrl = false;
  a.frames(2);
  EXPECT_EQ(doc.project.marker_uv.at(name), start);
  EXPECT_NEAR(doc.marker_uv(q, 0), start.x(), 1e-6);
}

TEST(StudioViews, CellViewHoverShowsTheMarkersValue) {
  App a;
  a.open(false);
  studio::Document& doc = a.doc();
  ASSERT_TRUE(doc.markers_complete);
  a.app.display().marker_cells = true;
  a.app.brush().region = 2;
  a.frames(2);
  EXPECT_GE(a.renderer.cell_calls, 1);
  EXPECT_EQ(a.renderer.cells_width, doc.masks.width());
  EXPECT_EQ(a.renderer.cells_markers, static_cast<int>(doc.marker_uv.rows()));
  ASSERT_EQ(a.renderer.last_cell_values.size(), static_cast<size_t>(doc.marker_weights.rows()));
  for (Eigen::Index q = 0; q < doc.marker_weights.rows(); ++q)
    EXPECT_EQ(a.renderer.last_cell_values[q], doc.marker_weights(q, 2));
  EXPECT_TRUE(a.renderer.last_uv_view.show_cells);
  // A texel of some cell, 20 px from every marker dot (so the hover is the cell's, not a dot's).
  int found = -1;
  glm::vec2 at(0.0f);
  for (int y = 0; y < doc.cells.height && found < 0; y += 7)
    for (int x = 0; x < doc.cells.width && found < 0; x += 7) {
      // ImGui floors the mouse position: test whole pixels, and a cell that holds the pixels around it too.
      const glm::vec2 s =
          glm::floor(a.app.uvToScreen({(x + 0.5f) / doc.cells.width, 1.0f - (y + 0.5f) / doc.cells.height}));
      auto cellAt = [&](const glm::vec2& screen) {
        const glm::vec2 uv = a.app.screenToUv(screen);
        const int cx = static_cast<int>(std::floor(uv.x * doc.cells.width));
        const int cy = static_cast<int>(std::floor((1.0f - uv.y) * doc.cells.height));
        return cx < 0 || cy < 0 || cx >= doc.cells.width || cy >= doc.cells.height ? -1 : doc.cells.at(cx, cy);
      };
      const int q = cellAt(s);
      if (q < 0 || cellAt(s + glm::vec2(2, 0)) != q || cellAt(s - glm::vec2(2, 0)) != q ||
          cellAt(s + glm::vec2(0, 2)) != q || cellAt(s - glm::vec2(0, 2)) != q)
        continue;
      bool clear = true;
      for (int m = 0; m < doc.marker_uv.rows() && clear; ++m)
        clear = glm::length(a.app.uvToScreen({doc.marker_uv(m, 0), doc.marker_uv(m, 1)}) - s) > 20.0f;
      const studio::ScreenRect r = a.app.uvViewRect();
      if (clear && s.x > r.min.x + 5 && s.x < r.max.x - 5 && s.y > r.min.y + 5 && s.y < r.max.y - 5) found = q, at = s;
    }
  ASSERT_GE(found, 0);
  HeadlessImGui::mouse(at.x, at.y, false);
  a.frames(2);
  EXPECT_EQ(a.app.cellHover().marker, found);
  EXPECT_EQ(a.app.cellHover().region, 2);
  EXPECT_EQ(a.app.cellHover().value, doc.marker_weights(found, 2));
  // Another region re-colours the cells.
  a.app.brush().region = 0;
  a.frames(1);
  for (Eigen::Index q = 0; q < doc.marker_weights.rows(); ++q)
    EXPECT_EQ(a.renderer.last_cell_values[q], doc.marker_weights(q, 0));
  // Off: no hover.
  a.app.display().marker_cells = false;
  a.frames(1);
  EXPECT_EQ(a.app.cellHover().marker, -1);
  EXPECT_FALSE(a.renderer.last_uv_view.show_cells);
}

TEST(StudioViews, SideBySideShowsTwoViewsWithTheGlobalSolve) {
  App a;
  a.open();
  a.app.display().side_by_side = true;
  a.frames(1);
  ASSERT_TRUE(a.app.waitForCompareSolve(test_support::kJobWaitSeconds));
  a.app.clock().seek(200);
  a.frames(2);
  ASSERT_TRUE(a.app.hasCompareSolve());
  EXPECT_TRUE(a.renderer.last_viewport.side_by_side);
  // Two panes of half the width, one camera: the projection is the pane's.
  const studio::ScreenRect full = a.app.viewportRect(), left = a.app.viewportPane(0), right = a.app.viewportPane(1);
  EXPECT_EQ(left.min.x, full.min.x);
  EXPECT_EQ(right.max.x, full.max.x);
  EXPECT_EQ(left.max.x, right.min.x);
  EXPECT_NEAR(left.size().x, 0.5f * full.size().x, 1.0f);
  const int w = a.renderer.last_viewport.width, h = a.renderer.last_viewport.height;
  const glm::mat4 pane_projection = a.app.camera().projection(static_cast<float>(w / 2) / h);
  EXPECT_EQ(a.renderer.last_viewport.projection, pane_projection);
  EXPECT_EQ(a.app.viewportPaneAt(left.min + glm::vec2(5.0f)), 0);
  EXPECT_EQ(a.app.viewportPaneAt(right.max - glm::vec2(5.0f)), 1);
  // The left pane's weights: the global solve of frame 200 in every region row.
  const Eigen::MatrixXf& global = a.renderer.last_compare_weights;
  studio::Document& doc = a.doc();
  ASSERT_EQ(global.rows(), doc.regionCount());
  ASSERT_EQ(global.cols(), doc.rig.shapeCount());
  for (int k = 1; k < global.rows(); ++k)
    EXPECT_EQ(global.row(k), global.row(0));
  EXPECT_EQ(global, a.app.compareFrameWeights());
  // A one-sided frame: the localized weights differ by region, the global ones cannot.
  EXPECT_GT((a.renderer.last_frame_weights.row(0) - a.renderer.last_frame_weights.row(1)).cwiseAbs().maxCoeff(), 0.05f);
  EXPECT_GT(global.maxCoeff(), 0.05f);
  a.app.display().side_by_side = false;
  a.frames(1);
  EXPECT_FALSE(a.renderer.last_viewport.side_by_side);
}

TEST(StudioViews, PaintingResolvesTheCurrentFrameWithinTheStroke) {
  App a;
  a.open();
  studio::Document& doc = a.doc();
  a.app.clock().seek(200);
  a.frames(2);
  const Eigen::MatrixXf before = a.app.frameWeights();
  // Paint region 0 (left upper) over the whole right half: the right markers' region weights move.
  a.app.brush().region = 0;
  a.app.brush().strength = 1.0f;
  a.app.brush().radius = 0.12f;
  for (int i = 0; i <= 8; ++i) {
    const glm::vec2 s = a.app.uvToScreen({0.25f, 0.2f + 0.07f * i});
    HeadlessImGui::mouse(s.x, s.y, true);
    a.frames(1);
  }
  // Still inside the stroke: no background solve ran, yet the frame was re-solved with the live m_k(q).
  EXPECT_FALSE(a.app.solving());
  EXPECT_GT(a.app.liveSolveCount(), 0);
  EXPECT_GT((a.app.frameWeights() - before).cwiseAbs().maxCoeff(), 1e-3f);
  EXPECT_EQ(a.renderer.last_frame_weights, a.app.frameWeights()) << "the renderer has the live weights";
  // Independently: the same one-frame solve from the engine.
  const studio::SolveResult& solve = *a.app.solve();
  engine::FrameResolve check;
  ASSERT_TRUE(
      check.setup(solve.setup->S, doc.marker_weights.cast<double>(), solve.setup->settings, doc.solved_shapes).ok());
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  ASSERT_TRUE(solve.targets->frame(200, t, present));
  const Eigen::VectorXd previous = solve.weights.col(199).cast<double>();
  Eigen::MatrixXd W;
  ASSERT_EQ(check.solve(t, present.data(), &previous, W), solver::SolveError::none);
  EXPECT_LT((W.transpose().cast<float>() - a.app.frameWeights()).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_LT(a.app.liveSolveMs(), 200.0);
  HeadlessImGui::mouse(10.0f, 10.0f, false);
  a.frames(2); // the stroke ends in the first frame, its re-solve starts in the next
  EXPECT_TRUE(a.app.solving() || a.app.solve()->mask_revision == doc.mask_weights_revision)
      << "the whole take re-solves after the stroke";
}

TEST(StudioViews, ResidualHeatColoursTheMarkersByTheirFit) {
  App a;
  a.open();
  studio::Document& doc = a.doc();
  a.app.display().residual_heat = true;
  a.app.clock().seek(200);
  a.frames(2);
  const Eigen::VectorXf& r = a.app.markerResiduals();
  ASSERT_EQ(r.size(), static_cast<Eigen::Index>(doc.project.face_markers.size()));
  const studio::SolveResult& solve = *a.app.solve();
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  solve.targets->frame(200, t, present);
  const Eigen::VectorXf expected =
      engine::markerResiduals(solve.setup->S, a.app.frameWeights().transpose().cast<double>(),
                              doc.marker_weights.cast<double>(), t, present.data());
  int best = -1, worst = -1;
  for (int q = 0; q < r.size(); ++q) {
    if (std::isnan(expected[q])) {
      EXPECT_TRUE(std::isnan(r[q]));
      continue;
    }
    EXPECT_FLOAT_EQ(r[q], expected[q]);
    if (best < 0 || r[q] < r[best]) best = q;
    if (worst < 0 || r[q] > r[worst]) worst = q;
  }
  ASSERT_GE(best, 0);
  EXPECT_GT(a.app.heatScale(), 0.0f);
  // The dots: the best fit is blue, the worst red (the renderer gets one dot per marker on the layout).
  ASSERT_EQ(a.renderer.last_markers.size(), doc.marker_points.size());
  const glm::vec3 cool = a.renderer.last_markers[best].colour, hot = a.renderer.last_markers[worst].colour;
  EXPECT_GT(cool.b, cool.r);
  if (r[worst] >= a.app.heatScale()) {
    EXPECT_GT(hot.r, hot.b);
  }
  // Off: the region colours come back.
  a.app.display().residual_heat = false;
  a.frames(1);
  EXPECT_NE(a.renderer.last_markers[best].colour, cool);
}

} // namespace
