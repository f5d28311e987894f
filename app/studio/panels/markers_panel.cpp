#include "panels/markers_panel.h"

#include <imgui.h>

namespace studio {

void drawMarkersPanel(MarkersPanelContext& context) {
  const Document& doc = context.document;
  int with_uv = 0;
  for (const std::string& name : doc.project.face_markers)
    with_uv += doc.project.marker_uv.count(name) != 0 ? 1 : 0;
  ImGui::TextDisabled("%zu face markers, %d with a UV", doc.project.face_markers.size(), with_uv);
  if (context.placement.running) {
    ImGui::ProgressBar(static_cast<float>(context.placement.progress), ImVec2(-1.0f, 0.0f), "placing markers...");
  } else {
    if (ImGui::Button("Place markers")) context.actions.placeMarkers();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Align the basis neutral frame's markers to the mesh (automatic start + ICP) and set every "
                        "marker's UV. Undoable.");
  }
  if (!context.placement_summary.empty())
    wrappedText(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], context.placement_summary);
}

} // namespace studio
