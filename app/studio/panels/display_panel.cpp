#include "panels/display_panel.h"

#include <imgui.h>

namespace studio {

void drawDisplayPanel(DisplayPanelContext& context) {
  DisplaySettings& display = context.display;
  ImGui::SliderFloat("Mask opacity", &display.mask_opacity, 0.0f, 1.0f, "%.2f");
  ImGui::Checkbox("Wireframe", &display.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Markers", &display.show_markers);
  ImGui::Checkbox("UV layout", &display.uv_wireframe);
  ImGui::Checkbox("Marker cells", &display.marker_cells);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The markers' UV Voronoi cells, coloured by m_k(q) of the brush region; hover for the values");
  ImGui::SameLine();
  ImGui::Checkbox("Residual heat", &display.residual_heat);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Marker dots coloured by how well the current frame fits them (mm)");
  if (display.residual_heat) {
    ImGui::SetNextItemWidth(120.0f * context.ui_scale);
    ImGui::SliderFloat("Heat max", &display.heat_max_mm, 0.0f, 10.0f, display.heat_max_mm > 0.0f ? "%.2f mm" : "auto");
  }
  ImGui::Checkbox("Global | localized", &display.side_by_side);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Split the 3D view: the global solve (one region) left, the localized solve right");
  ImGui::SameLine();
  ImGui::Checkbox("Move markers", &display.drag_markers);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Click-drag a marker dot in the UV view to move its UV (Shift+drag does it with this off; "
                      "off, strokes paint over the markers)");
}

} // namespace studio
