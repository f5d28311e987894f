// [SECTION] Rows
// [SECTION] Window
#include "panels/suggested_basis_window.h"

#include <cstdio>
#include <imgui.h>
#include <string>

#include "panels/panel_widgets.h"

namespace studio {
namespace {

// "412-431", or "EyebrowsMoCap.trc 412-431" when several takes were searched (as `mocapblend suggest-basis`).
std::string holdText(const engine::TakeBasisSuggestion& suggestion, const engine::BasisHold& hold) {
  if (!hold.valid()) return "-";
  const std::string frames = hold.first == hold.last ? std::to_string(hold.first)
                                                     : std::to_string(hold.first) + "-" + std::to_string(hold.last);
  if (suggestion.takes.size() < 2 || hold.take < 0 || hold.take >= static_cast<int>(suggestion.takes.size()))
    return frames;
  return suggestion.takes[hold.take].path.filename().string() + " " + frames;
}

// Why a row needs a look: no confident match, or frames another shape also landed on ("" when neither).
std::string rowWarning(const engine::TakeBasisSuggestion& suggestion, size_t row) {
  const engine::ShapeSuggestion& shape = suggestion.shapes[row];
  std::string text;
  char score[64];
  if (!shape.best.valid()) {
    text = "no frame of the take moves the markers this shape moves";
  } else if (!shape.confident) {
    std::snprintf(score, sizeof score, "%.2f, below %.2f", shape.best.score, suggestion.options.min_score);
    text = "no confident match (best score " + std::string(score) +
           "): the actor may never hold it in the searched takes; pick its frames by hand, or take it from the rig";
  }
  for (const int other : shape.overlaps) {
    if (other < 0 || other >= static_cast<int>(suggestion.shapes.size())) continue;
    if (!text.empty()) text += "\n";
    text += "overlaps \"" + suggestion.shape_names[other] + "\" (" + holdText(suggestion, shape.best) + " and " +
            holdText(suggestion, suggestion.shapes[other].best) + "): the take does not tell them apart there";
  }
  return text;
}

// [SECTION] Rows

void drawRow(SuggestedBasisWindowContext& context, size_t r) {
  const engine::TakeBasisSuggestion& suggestion = context.suggestion;
  StudioActions& actions = context.actions;
  const int row = static_cast<int>(r);
  const engine::ShapeSuggestion& shape = suggestion.shapes[r];
  ImGui::PushID(row);
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(suggestion.shape_names[r].c_str());
  ImGui::TableSetColumnIndex(1);
  ImGui::BeginDisabled(!shape.best.valid());
  if (ImGui::SmallButton((holdText(suggestion, shape.best) + "##go").c_str())) actions.jumpToSuggestion(row, -1);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show these frames on the timeline");
  ImGui::TableSetColumnIndex(2);
  ImGui::TextColored(shape.confident ? kGoodColour : kWarningColour, "%.2f", shape.best.score);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("mean cosine of the frames' motion with the shape's; amplitude %.2f of the rig's",
                      shape.best.amplitude);
  ImGui::TableSetColumnIndex(3);
  for (size_t i = 0; i < shape.runner_ups.size(); ++i) {
    const engine::BasisHold& runner = shape.runner_ups[i];
    char label[96];
    std::snprintf(label, sizeof label, "%s (%.2f)##runner%zu", holdText(suggestion, runner).c_str(), runner.score, i);
    if (i > 0) ImGui::SameLine();
    if (ImGui::SmallButton(label)) actions.jumpToSuggestion(row, static_cast<int>(i));
  }
  if (shape.runner_ups.empty()) ImGui::TextDisabled("-");
  ImGui::TableSetColumnIndex(4);
  const std::string warning = rowWarning(suggestion, r);
  if (warning.empty()) {
    ImGui::TextDisabled("ok");
  } else {
    ImGui::TextColored(kWarningColour, "%s", !shape.confident ? "not confident" : "overlaps");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", warning.c_str());
  }
  ImGui::TableSetColumnIndex(5);
  if (actions.suggestionAccepted(row)) {
    ImGui::TextColored(kGoodColour, "accepted");
  } else {
    ImGui::BeginDisabled(!shape.best.valid());
    if (ImGui::SmallButton("Accept")) actions.acceptSuggestion(row);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (actions.suggestionRejected(row))
      ImGui::TextDisabled("rejected");
    else if (ImGui::SmallButton("Reject"))
      actions.rejectSuggestion(row);
  }
  ImGui::PopID();
}

} // namespace

// [SECTION] Window

void drawSuggestedBasisWindow(SuggestedBasisWindowContext& context) {
  const float s = context.ui_scale;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowSize(ImVec2(640.0f * s, 380.0f * s), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin("Suggested basis", &context.open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const engine::TakeBasisSuggestion& suggestion = context.suggestion;
  for (const engine::SearchedTake& take : suggestion.takes)
    ImGui::TextDisabled("%s: %d frames at %g fps%s", take.path.filename().string().c_str(), take.frames, take.rate,
                        take.unstabilized_frames > 0 ? " (some frames could not be stabilized)" : "");
  ImGui::TextDisabled("rig to take: scale %.4g, neutral fit RMS %.2f mm; frames are 0-based",
                      suggestion.rig_poses.transform.scale, suggestion.rig_poses.fit_rms);
  int confident = 0, flagged = 0;
  for (size_t row = 0; row < suggestion.shapes.size(); ++row) {
    confident += suggestion.shapes[row].confident ? 1 : 0;
    flagged += rowWarning(suggestion, row).empty() ? 0 : 1;
  }
  if (ImGui::Button("Accept all confident")) context.actions.acceptConfidentSuggestions();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Every confident row not rejected becomes its shape's pose: one undo step");
  ImGui::SameLine();
  ImGui::TextDisabled("%d of %zu confident, %d to check", confident, suggestion.shapes.size(), flagged);

  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersOuter |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("##suggestions", 6, flags, ImVec2(0.0f, ImGui::GetContentRegionAvail().y))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("shape", ImGuiTableColumnFlags_None, 1.4f);
    ImGui::TableSetupColumn("frames", ImGuiTableColumnFlags_None, 1.2f);
    ImGui::TableSetupColumn("score", ImGuiTableColumnFlags_None, 0.5f);
    ImGui::TableSetupColumn("runner-ups", ImGuiTableColumnFlags_None, 2.0f);
    ImGui::TableSetupColumn("check", ImGuiTableColumnFlags_None, 1.0f);
    ImGui::TableSetupColumn("pose", ImGuiTableColumnFlags_None, 1.6f);
    ImGui::TableHeadersRow();
    for (size_t r = 0; r < suggestion.shapes.size(); ++r)
      drawRow(context, r);
    ImGui::EndTable();
  }
  ImGui::End();
}

} // namespace studio
