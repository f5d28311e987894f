#include "tools/marker_tool.h"

#include <algorithm>
#include <imgui.h>
#include <memory>
#include <string>
#include <utility>

namespace studio {

int MarkerTool::markerAt(const Document& doc, const UvViewCamera& view, const glm::vec2& screen, float ui_scale) {
  int nearest = -1;
  float best = 7.0f * ui_scale;
  for (int q = 0; q < static_cast<int>(doc.marker_points.size()) && q < doc.marker_uv.rows(); ++q) {
    if (doc.marker_points[q].face < 0) continue;
    const float d = glm::length(view.uvToScreen({doc.marker_uv(q, 0), doc.marker_uv(q, 1)}) - screen);
    if (d < best) best = d, nearest = q;
  }
  return nearest;
}

void MarkerTool::input(Document& doc, const UvViewCamera& view, const MarkerToolSettings& settings, bool hovered,
                       bool active, const glm::vec2& mouse, bool stroking) {
  const ImGuiIO& io = ImGui::GetIO();
  if (dragged_ < 0) {
    // A click on a marker dot (not Alt, no stroke) grabs it, with the marker tool on or Shift held.
    if (!hovered || stroking || io.KeyAlt || !(settings.enabled || io.KeyShift) || !settings.markers_shown ||
        !ImGui::IsMouseClicked(ImGuiMouseButton_Left))
      return;
    const int q = markerAt(doc, view, mouse, settings.ui_scale);
    if (q < 0) return;
    dragged_ = selected_ = q;
    before_ = ProjectPoses::of(doc.project);
    offset_ = glm::vec2(doc.marker_uv(q, 0), doc.marker_uv(q, 1)) - view.screenToUv(mouse);
    ++revision_;
    return;
  }
  const int q = dragged_;
  const std::string& name = doc.project.face_markers[q];
  if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    // Follow the mouse, but only over the paintable layout: a marker off it would have no cell and no surface point.
    const glm::vec2 uv = view.screenToUv(mouse) + offset_;
    const engine::UvCoverage& coverage = doc.coverage;
    if (uv.x < 0.0f || uv.x >= 1.0f || uv.y <= 0.0f || uv.y > 1.0f || coverage.covered.empty()) return;
    const int x = std::min(static_cast<int>(uv.x * coverage.width), coverage.width - 1);
    const int y = std::min(static_cast<int>((1.0f - uv.y) * coverage.height), coverage.height - 1);
    if (!coverage.at(x, y)) return;
    doc.project.marker_uv[name] = Eigen::Vector2d(uv.x, uv.y);
    doc.marker_uv.row(q) << uv.x, uv.y;
    ++revision_;
    return;
  }
  // Released: one undo step (ProjectEditCommand bumps project_revision, so the cells, m_k(q) and the solve follow).
  const Eigen::Vector2d before =
      before_->marker_uv.count(name) ? before_->marker_uv.at(name) : Eigen::Vector2d(-1.0, -1.0);
  const auto now = doc.project.marker_uv.find(name);
  if (now != doc.project.marker_uv.end() && now->second != before)
    doc.undo.pushCommand(std::make_unique<ProjectEditCommand>(&doc, std::move(*before_), "Move " + name));
  before_.reset();
  dragged_ = -1;
  ++revision_;
}

void MarkerTool::reset() {
  dragged_ = selected_ = -1;
  before_.reset();
  ++revision_;
}

} // namespace studio
