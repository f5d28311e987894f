#include "panels/project_panel.h"

#include <imgui.h>

namespace studio {

void drawProjectPanel(ProjectPanelContext& context) {
  const Document& doc = context.document;
  ImGui::TextUnformatted(doc.project.file.filename().string().c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", doc.project.file.string().c_str());
  ImGui::TextDisabled("%d vertices, %d shapes", doc.rig.vertexCount(), doc.rig.shapeCount());
  ImGui::TextDisabled("%zu face markers, %dx%d masks", doc.project.face_markers.size(), doc.masks.width(),
                      doc.masks.height());
  ImGui::TextDisabled("solve: %s", engine::solveModeName(doc.project.mode));
  if (ImGui::Button(doc.undo.isModified() ? "Save *" : "Save")) context.actions.save();
  ImGui::SameLine();
  if (ImGui::Button("Save As...")) context.actions.showSaveAsDialog();
}

} // namespace studio
