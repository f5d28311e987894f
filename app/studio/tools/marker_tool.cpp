#include "tools/marker_tool.h"

#include <imgui.h>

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
    if (q < 0 || !doc.beginMarkerMove(q)) return;
    dragged_ = selected_ = q;
    offset_ = glm::vec2(doc.marker_uv(q, 0), doc.marker_uv(q, 1)) - view.screenToUv(mouse);
    ++revision_;
    return;
  }
  if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    // Follow the mouse (the session keeps the marker on the paintable layout).
    const glm::vec2 uv = view.screenToUv(mouse) + offset_;
    if (doc.dragMarker(Eigen::Vector2d(uv.x, uv.y))) ++revision_;
    return;
  }
  // Released: one undo step "Move <marker>" (the session rebuilds the cells and m_k(q); the solve follows).
  doc.endMarkerMove();
  dragged_ = -1;
  ++revision_;
}

void MarkerTool::reset() {
  dragged_ = selected_ = -1;
  ++revision_;
}

} // namespace studio
