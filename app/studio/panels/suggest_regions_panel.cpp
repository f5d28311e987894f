// The "Suggest regions" window: parameters, then the suggested regions and their report, Accept / Cancel.
//
// [SECTION] Parameters
// [SECTION] Regions
// [SECTION] Report
#include "panels/suggest_regions_panel.h"

#include <algorithm>
#include <cstdio>
#include <imgui.h>
#include <string>

#include "panels/panel_widgets.h"
#include "region_palette_colour.h"

namespace studio {
namespace {

const char* sideName(engine::FaceSide side) {
  switch (side) {
  case engine::FaceSide::left:
    return "left";
  case engine::FaceSide::right:
    return "right";
  case engine::FaceSide::none:
    break;
  }
  return "-";
}

void colourSwatch(int region) {
  const glm::vec3 c = regionPaletteColour(region);
  ImGui::ColorButton("##colour", ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                     ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
}

// [SECTION] Parameters

bool drawParameters(SuggestRegionsUi& ui, const Document& doc) {
  ImGui::SliderInt("regions (K)", &ui.regions, 1, engine::kMaxSuggestedRegions, "%d", ImGuiSliderFlags_AlwaysClamp);
  static const char* kSides[] = {"auto", "split", "none"};
  int sides = static_cast<int>(ui.sides);
  if (ImGui::Combo("sides", &sides, kSides, 3)) ui.sides = static_cast<engine::SideSplit>(sides);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("auto: left/right pairs when K is even; split: always (an odd K keeps one region across the "
                      "middle); none: cluster the whole face");
  const double feather_min = 0.0, feather_max = 0.5;
  ImGui::SliderScalar("feather", ImGuiDataType_Double, &ui.feather, &feather_min, &feather_max, "%.3f",
                      ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Blend width across region boundaries, a share of the UV layout's size (0 = hard edges)");
  ImGui::TextDisabled("masks at %dx%d (the project's resolution), from the rig's deformation", doc.masks.width(),
                      doc.masks.height());
  bool compute = false;
  if (ui.job.running()) {
    ImGui::ProgressBar(static_cast<float>(ui.job.progress()), ImVec2(-1.0f, 0.0f), "suggesting regions...");
  } else {
    compute = ImGui::Button("Compute");
  }
  if (!ui.error.empty()) wrappedText(kErrorColour, ui.error);
  return compute;
}

// [SECTION] Regions

void drawRegions(const MaskSuggestionResult& result) {
  const engine::MaskSuggestion& s = result.suggestion;
  ImGui::TextDisabled("%zu regions (%s), feather %.3g, %.1f s", s.regions.size(),
                      s.split ? "left/right pairs" : "not split", result.options.feather, result.seconds);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("left side: %s", s.left_evidence.c_str());
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersOuter | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("##suggested_regions", 4, flags)) {
    ImGui::TableSetupColumn("region", ImGuiTableColumnFlags_None, 1.6f);
    ImGui::TableSetupColumn("side", ImGuiTableColumnFlags_None, 0.6f);
    ImGui::TableSetupColumn("vertices", ImGuiTableColumnFlags_None, 0.7f);
    ImGui::TableSetupColumn("moves most", ImGuiTableColumnFlags_None, 1.4f);
    ImGui::TableHeadersRow();
    for (size_t k = 0; k < s.regions.size(); ++k) {
      const engine::SuggestedRegion& region = s.regions[k];
      ImGui::PushID(static_cast<int>(k));
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      colourSwatch(static_cast<int>(k));
      ImGui::SameLine();
      ImGui::TextUnformatted(region.name.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(sideName(region.side));
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%d", region.vertices);
      ImGui::TableSetColumnIndex(3);
      ImGui::TextUnformatted(region.top_shape.c_str());
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  for (const std::string& note : s.notes)
    ImGui::TextColored(kWarningColour, "note: %s", note.c_str());
}

// [SECTION] Report

void drawReport(const MaskSuggestionResult& result, double min_influence) {
  if (!ImGui::TreeNodeEx("Per region: shapes solved, markers weighted", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextDisabled("solved: region influence >= %g; weighted: >= %.0f%% of the marker's cell", min_influence,
                      100.0 * engine::kWeightedMarkerShare);
  for (size_t k = 0; k < result.reports.size(); ++k) {
    const engine::RegionReport& r = result.reports[k];
    ImGui::PushID(static_cast<int>(k));
    colourSwatch(static_cast<int>(k));
    ImGui::SameLine();
    std::string shapes;
    for (const auto& [name, influence] : r.shapes) {
      char text[96];
      std::snprintf(text, sizeof text, "%s%s %.2f", shapes.empty() ? "" : ", ", name.c_str(), influence);
      shapes += text;
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::Text("%s: solves %zu shape%s%s%s", r.region.c_str(), r.shapes.size(), r.shapes.size() == 1 ? "" : "s",
                shapes.empty() ? "" : ": ", shapes.c_str());
    if (!r.markers_placed) {
      ImGui::TextDisabled("  markers: not placed yet (Markers > Place markers)");
    } else {
      std::string markers;
      for (const std::string& m : r.markers)
        markers += (markers.empty() ? "" : ", ") + m;
      ImGui::TextDisabled("  weights %zu marker%s%s%s", r.markers.size(), r.markers.size() == 1 ? "" : "s",
                          markers.empty() ? "" : ": ", markers.c_str());
    }
    if (!r.warning.empty()) ImGui::TextColored(kWarningColour, "  %s", r.warning.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopID();
  }
  ImGui::TreePop();
}

} // namespace

std::string suggestRegionsLabel(int regions) {
  return "Suggest " + std::to_string(regions) + (regions == 1 ? " region" : " regions");
}

SuggestRegionsAction drawSuggestRegionsWindow(SuggestRegionsUi& ui, const Document& doc, ImVec2 anchor,
                                              float ui_scale) {
  if (!ui.window) return SuggestRegionsAction::kNone;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowSize(ImVec2(540.0f * ui_scale, std::min(440.0f * ui_scale, io.DisplaySize.y * 0.55f)),
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(anchor, ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
  bool open = true;
  if (!ImGui::Begin("Suggest regions", &open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return open ? SuggestRegionsAction::kNone : SuggestRegionsAction::kCancel;
  }
  SuggestRegionsAction action = SuggestRegionsAction::kNone;
  if (drawParameters(ui, doc)) action = SuggestRegionsAction::kCompute;
  if (ui.result) {
    ImGui::Separator();
    ImGui::TextWrapped("Preview: the views show these %zu regions in place of the project's %d. Nothing changes "
                       "until Accept, which replaces the masks and the region names (one undo step).",
                       ui.result->suggestion.regions.size(), doc.regionCount());
    if (ImGui::Button("Accept")) action = SuggestRegionsAction::kAccept;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: replaces the masks and region names (Edit > Undo restores them)",
                        suggestRegionsLabel(static_cast<int>(ui.result->suggestion.regions.size())).c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) action = SuggestRegionsAction::kCancel;
    drawRegions(*ui.result);
    drawReport(*ui.result, doc.project.min_influence);
  }
  ImGui::End();
  if (!open) action = SuggestRegionsAction::kCancel;
  return action;
}

} // namespace studio
