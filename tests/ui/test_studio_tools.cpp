// The studio's tools on their own, without the Studio: PaintTool (strokes, Esc, mirror), MarkerTool (grab with the
// tool on or Shift, one undo step per move), CameraTool (orbit, pan, zoom in both views) and the UV view's camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>

#include "document.h"
#include "studio_test_support.h"
#include "tools/camera_tool.h"
#include "tools/marker_tool.h"
#include "tools/paint_tool.h"
#include "uv_view_camera.h"

namespace {

using test_support::HeadlessImGui;

std::unique_ptr<studio::Document> sampleDocument(const test_support::TempDir& dir) {
  std::unique_ptr<studio::Document> doc;
  const engine::Status status = engine::openProjectSession(test_support::writeSample(dir), doc);
  EXPECT_TRUE(status.ok()) << status.text();
  return doc;
}

// The region with the least share at every one of `uvs`, so that painting it changes the masks there.
int leastRegion(const engine::MaskImage& mask, std::initializer_list<glm::vec2> uvs) {
  auto share = [&](int k) {
    float most = 0.0f;
    for (const glm::vec2& uv : uvs)
      most = std::max(most, mask.at(k, mask.texelX(uv.x), mask.texelY(uv.y)));
    return most;
  };
  int least = 0;
  for (int k = 1; k < mask.regions; ++k)
    if (share(k) < share(least)) least = k;
  EXPECT_LT(share(least), 1.0f);
  return least;
}

studio::PaintPointer at(float u, float v) {
  return {true, glm::vec2(u, v), -1, 1.0 / 60.0};
}

// One ImGui frame around `body`, with the mouse at `mouse` and the left button as given.
template <class Body>
void frame(const glm::vec2& mouse, bool left, Body&& body) {
  HeadlessImGui::mouse(mouse.x, mouse.y, left);
  ImGui::NewFrame();
  body();
  ImGui::Render();
}

TEST(PaintTool, AStrokeIsOneUndoStepAndEscRollsItBack) {
  test_support::TempDir dir;
  auto doc = sampleDocument(dir);
  ASSERT_NE(doc, nullptr);
  const std::vector<float> before = doc->masks.image.data;
  const int steps = doc->undo.undoCount();
  engine::Brush brush;
  brush.region = leastRegion(doc->masks.image, {{0.40f, 0.55f}, {0.50f, 0.55f}, {0.52f, 0.55f}});
  studio::PaintTool tool;
  ASSERT_TRUE(tool.input(*doc, brush, false, true, at(0.40f, 0.55f)).ok());
  EXPECT_TRUE(tool.stroking());
  EXPECT_EQ(tool.pane(), -1);
  EXPECT_EQ(tool.strokes(), 1u);
  tool.input(*doc, brush, false, true, at(0.44f, 0.55f));
  EXPECT_NE(doc->masks.image.data, before);
  tool.input(*doc, brush, false, true, {}); // released
  EXPECT_FALSE(tool.stroking());
  EXPECT_EQ(doc->undo.undoCount(), steps + 1);

  // Esc: the masks roll back, and the button still held paints nothing until it is released.
  const std::vector<float> painted = doc->masks.image.data;
  tool.input(*doc, brush, false, true, at(0.50f, 0.55f));
  EXPECT_TRUE(tool.cancel());
  EXPECT_EQ(doc->masks.image.data, painted);
  tool.trackButton(true);
  tool.input(*doc, brush, false, true, at(0.52f, 0.55f));
  EXPECT_FALSE(tool.stroking()) << "no dab while the button is still held after Esc";
  EXPECT_EQ(doc->masks.image.data, painted);
  tool.trackButton(false);
  tool.input(*doc, brush, false, true, at(0.52f, 0.55f));
  EXPECT_TRUE(tool.stroking());
  EXPECT_FALSE(tool.cancel() && tool.cancel()) << "a second Esc has no stroke to cancel";
  EXPECT_EQ(doc->undo.undoCount(), steps + 1);
}

TEST(PaintTool, NoStrokeOpensWhileItMayNotAndOffTheLayoutThereIsNoDab) {
  test_support::TempDir dir;
  auto doc = sampleDocument(dir);
  ASSERT_NE(doc, nullptr);
  const std::vector<float> before = doc->masks.image.data;
  engine::Brush brush;
  studio::PaintTool tool;
  tool.input(*doc, brush, false, false, at(0.40f, 0.55f)); // a preview is shown
  EXPECT_FALSE(tool.stroking());
  // Off the layout: the stroke opens (it belongs to this press) but paints nothing until the pointer is back on it.
  tool.input(*doc, brush, false, true, {true, std::nullopt, 1, 1.0 / 60.0});
  EXPECT_TRUE(tool.stroking());
  EXPECT_EQ(tool.pane(), 1);
  EXPECT_EQ(doc->masks.image.data, before);
  tool.end();
  EXPECT_FALSE(tool.stroking());
}

TEST(PaintTool, MirrorPaintsBothSides) {
  test_support::TempDir dir;
  auto doc = sampleDocument(dir);
  ASSERT_NE(doc, nullptr);
  const engine::MaskImage& mask = doc->masks.image;
  const int y = mask.texelY(0.55f), left = mask.texelX(0.30f), right = mask.texelX(0.70f);
  engine::Brush brush;
  brush.region = leastRegion(mask, {{0.30f, 0.55f}, {0.70f, 0.55f}}); // painting it raises both sides
  brush.strength = 1.0f;
  brush.hardness = 1.0f;
  const float left_before = mask.at(brush.region, left, y), right_before = mask.at(brush.region, right, y);
  studio::PaintTool tool;
  tool.input(*doc, brush, true, true, at(0.30f, 0.55f));
  tool.end();
  EXPECT_GT(mask.at(brush.region, left, y), left_before);
  EXPECT_GT(mask.at(brush.region, right, y), right_before) << "mirrored across u = 0.5";
}

TEST(UvViewCamera, MapsBothWaysAndZoomsAboutTheCursor) {
  studio::UvViewCamera camera;
  camera.rect = {{100.0f, 50.0f}, {500.0f, 450.0f}};
  camera.fit();
  EXPECT_FLOAT_EQ(camera.zoom, 0.96f * 400.0f);
  const glm::vec2 centre = camera.uvToScreen({0.5f, 0.5f});
  EXPECT_FLOAT_EQ(centre.x, 300.0f);
  EXPECT_FLOAT_EQ(centre.y, 250.0f);
  EXPECT_LT(camera.uvToScreen({0.5f, 1.0f}).y, centre.y) << "v points up";
  const glm::vec2 cursor(180.0f, 120.0f);
  const glm::vec2 uv = camera.screenToUv(cursor);
  camera.zoomAbout(cursor, 3.0f);
  EXPECT_GT(camera.zoom, 0.96f * 400.0f);
  EXPECT_NEAR(camera.screenToUv(cursor).x, uv.x, 1e-5f);
  EXPECT_NEAR(camera.screenToUv(cursor).y, uv.y, 1e-5f);
  camera.pan({10.0f, 0.0f});
  EXPECT_NEAR(camera.screenToUv(cursor + glm::vec2(10.0f, 0.0f)).x, uv.x, 1e-5f) << "the layout follows the drag";
}

TEST(CameraTool, OrbitsPansAndZoomsAndLeavesTheLeftButtonToPainting) {
  HeadlessImGui imgui;
  studio::CameraTool tool;
  studio::OrbitCamera camera;
  const glm::vec2 p(300.0f, 300.0f);
  bool took = false;
  // LMB alone: the camera takes nothing (it paints).
  frame(p, true, [&] { took = tool.viewportInput(camera, true, true, 400.0f); });
  EXPECT_FALSE(took);
  frame(p + glm::vec2(20.0f, 0.0f), true, [&] { took = tool.viewportInput(camera, true, true, 400.0f); });
  EXPECT_FALSE(took);
  EXPECT_EQ(camera.yaw, 0.0f);
  frame(p, false, [&] { tool.viewportInput(camera, true, false, 400.0f); });
  // Alt+LMB orbits, and the drag stays an orbit once Alt is let go.
  ImGui::GetIO().KeyAlt = true;
  frame(p, true, [&] { took = tool.viewportInput(camera, true, true, 400.0f); });
  EXPECT_TRUE(took);
  EXPECT_TRUE(tool.orbiting());
  ImGui::GetIO().KeyAlt = false;
  frame(p + glm::vec2(30.0f, 0.0f), true, [&] { took = tool.viewportInput(camera, true, true, 400.0f); });
  EXPECT_TRUE(took);
  EXPECT_NE(camera.yaw, 0.0f);
  frame(p, false, [&] { tool.viewportInput(camera, true, false, 400.0f); });
  EXPECT_FALSE(tool.orbiting());
  // The wheel zooms.
  const float distance = camera.distance;
  ImGui::GetIO().MouseWheel = 1.0f;
  frame(p, false, [&] { tool.viewportInput(camera, true, false, 400.0f); });
  EXPECT_LT(camera.distance, distance);
  // The UV view: MMB pans, LMB does not.
  studio::UvViewCamera uv;
  uv.rect = {{0.0f, 0.0f}, {400.0f, 400.0f}};
  uv.fit();
  bool pan = false;
  frame(p, true, [&] { pan = tool.uvViewInput(uv, true, true, p); });
  EXPECT_FALSE(pan);
  ImGui::GetIO().MouseDown[2] = true;
  frame(p, false, [&] { pan = tool.uvViewInput(uv, true, true, p); });
  frame(p + glm::vec2(40.0f, 0.0f), false, [&] { pan = tool.uvViewInput(uv, true, true, p); });
  EXPECT_TRUE(pan);
  EXPECT_LT(uv.centre.x, 0.5f);
  ImGui::GetIO().MouseDown[2] = false;
}

TEST(MarkerTool, GrabsWithTheToolOnOrShiftAndMovesAsOneUndoStep) {
  test_support::TempDir dir;
  auto doc = sampleDocument(dir);
  ASSERT_NE(doc, nullptr);
  const int q = test_support::interiorMarker(*doc);
  ASSERT_GE(q, 0);
  HeadlessImGui imgui;
  studio::UvViewCamera view;
  view.rect = {{0.0f, 0.0f}, {600.0f, 600.0f}};
  view.fit();
  studio::MarkerTool tool;
  auto dotOf = [&] { return view.uvToScreen({doc->marker_uv(q, 0), doc->marker_uv(q, 1)}); };
  EXPECT_EQ(studio::MarkerTool::markerAt(*doc, view, dotOf() + glm::vec2(2.0f, 0.0f), 1.0f), q);
  auto drag = [&](const studio::MarkerToolSettings& settings) {
    const glm::vec2 dot = dotOf();
    frame(dot, false, [&] { tool.input(*doc, view, settings, true, false, dot, false); });
    frame(dot, true, [&] { tool.input(*doc, view, settings, true, true, dot, false); });
    const bool grabbed = tool.dragged() == q;
    const glm::vec2 to = dot + glm::vec2(6.0f, 4.0f);
    frame(to, true, [&] { tool.input(*doc, view, settings, true, true, to, false); });
    frame(to, false, [&] { tool.input(*doc, view, settings, true, false, to, false); });
    return grabbed;
  };
  const int steps = doc->undo.undoCount();
  const Eigen::RowVector2f before = doc->marker_uv.row(q);
  // Off and without Shift: a drag on the dot is the brush's.
  EXPECT_FALSE(drag({false, true, 1.0f}));
  EXPECT_EQ(doc->undo.undoCount(), steps);
  // Hidden dots cannot be grabbed.
  EXPECT_FALSE(drag({true, false, 1.0f}));
  // Shift+drag moves it with the tool off; the release is one undo step.
  ImGui::GetIO().KeyShift = true;
  const std::uint64_t revision = tool.revision();
  EXPECT_TRUE(drag({false, true, 1.0f}));
  ImGui::GetIO().KeyShift = false;
  EXPECT_EQ(tool.dragged(), -1);
  EXPECT_EQ(tool.selected(), q);
  EXPECT_GT(tool.revision(), revision);
  EXPECT_EQ(doc->undo.undoCount(), steps + 1);
  EXPECT_EQ(doc->undo.undoLabel(), "Move " + doc->project.face_markers[q]);
  EXPECT_GT((doc->marker_uv.row(q) - before).norm(), 0.0f) << "the marker moved";
  // With the tool on, a plain drag grabs (from where the marker is now).
  EXPECT_TRUE(drag({true, true, 1.0f}));
  EXPECT_EQ(doc->undo.undoCount(), steps + 2);
  // Never during a stroke.
  const glm::vec2 dot = dotOf();
  frame(dot, false, [&] { tool.input(*doc, view, {true, true, 1.0f}, true, false, dot, true); });
  frame(dot, true, [&] { tool.input(*doc, view, {true, true, 1.0f}, true, true, dot, true); });
  EXPECT_EQ(tool.dragged(), -1);
  tool.reset();
  EXPECT_EQ(tool.selected(), -1);
}

} // namespace
