// [SECTION] Region rows
// [SECTION] Rename
// [SECTION] Shapes solved in the region
#include "panels/regions_panel.h"

#include <cstdio>
#include <imgui.h>
#include <string>

namespace studio {
namespace {

// [SECTION] Region rows

void drawRegionRows(RegionsPanelContext& context) {
  RegionsPanelUi& ui = context.ui;
  const Document& doc = context.document;
  for (int k = 0; k < doc.regionCount(); ++k) {
    ImGui::PushID(k);
    glm::vec3& colour = ui.colours[k];
    if (ImGui::ColorEdit3("##colour", &colour.r, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel))
      ++ui.looks_revision;
    ImGui::SameLine();
    bool visible = ui.visible[k];
    if (ImGui::Checkbox("##visible", &visible)) {
      ui.visible[k] = visible;
      ++ui.looks_revision;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show / hide");
    ImGui::SameLine();
    const bool solo = ui.solo == k;
    if (solo) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.15f, 1.0f));
    if (ImGui::SmallButton("S")) {
      ui.solo = solo ? -1 : k;
      ++ui.looks_revision;
    }
    if (solo) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Solo");
    ImGui::SameLine();
    if (ImGui::Selectable(doc.masks.region_names[k].c_str(), ui.selected == k)) ui.selected = k;
    ImGui::PopID();
  }
  if (ImGui::Button("+ Add")) context.actions.addRegion("");
  ImGui::SameLine();
  ImGui::BeginDisabled(doc.regionCount() < 2);
  if (ImGui::Button("- Remove")) context.actions.removeRegion(ui.selected);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Suggest regions...")) context.actions.showSuggestRegions();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Suggest K region masks from the rig's deformation, previewed before they replace these");
}

// [SECTION] Rename

// Renames the selected region; one undo step when the field is left after an edit.
void drawRenameField(RegionsPanelContext& context) {
  RegionsPanelUi& ui = context.ui;
  const Document& doc = context.document;
  // The field shows the selected region's name unless it is being typed in (a region edit or an undo may have
  // changed the name or the selection).
  if (!ui.rename_typing && ui.selected < doc.regionCount() &&
      (ui.rename_region != ui.selected || doc.masks.region_names[ui.selected] != ui.rename_buffer)) {
    ui.rename_region = ui.selected;
    std::snprintf(ui.rename_buffer, static_cast<size_t>(ui.rename_capacity), "%s",
                  doc.masks.region_names[ui.selected].c_str());
  }
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputText("##rename", ui.rename_buffer, static_cast<size_t>(ui.rename_capacity));
  ui.rename_typing = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    if (!context.actions.renameRegion(ui.rename_region, ui.rename_buffer))
      ui.rename_region = -1; // restore the old name next frame
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rename the selected region");
  ImGui::TextDisabled("click a region to paint it");
}

// [SECTION] Shapes solved in the region

// The selected region's shapes with their region influence, the unsolved ones greyed.
void drawRegionShapes(const Document& doc, int region) {
  const std::vector<RegionShapeRow> rows = regionShapeRows(doc, region);
  if (rows.empty()) return;
  const std::string title =
      "Shapes solved in " + doc.masks.region_names[static_cast<size_t>(region)] + "###regionshapes";
  if (!ImGui::TreeNode(title.c_str())) return;
  // Each shape with its region influence: the share of its deformation under this region's mask. A greyed shape is
  // not solved here (its weight is 0 and it is not exported for the region).
  for (const RegionShapeRow& row : rows) {
    if (row.solved)
      ImGui::Text("%-16s %5.1f%%", row.name.c_str(), 100.0 * row.influence);
    else
      ImGui::TextDisabled("%-16s %5.1f%%", row.name.c_str(), 100.0 * row.influence);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(row.solved
                            ? "solved here: %.1f%% of its deformation is under this region (min influence %.0f%%)"
                            : "not solved here: %.1f%% of its deformation is under this region, below the min "
                              "influence of %.0f%% (or excluded): its weight is 0 and it is not exported",
                        100.0 * row.influence, 100.0 * doc.project.min_influence);
  }
  ImGui::TreePop();
}

} // namespace

void drawRegionsPanel(RegionsPanelContext& context) {
  drawRegionRows(context);
  drawRenameField(context);
  drawRegionShapes(context.document, context.ui.selected);
}

} // namespace studio
