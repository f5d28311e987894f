// [SECTION] Poses
// [SECTION] Editor
// [SECTION] Preview
// [SECTION] Suggest from take
// [SECTION] Diagnostics
#include "panels/basis_panel.h"

#include <algorithm>
#include <imgui.h>
#include <set>

#include "engine/solve/head_stabilizer.h"

namespace studio {
namespace {

std::string framesText(const engine::BasisFrames& frames) {
  if (frames.from_rig) return "rig";
  if (frames.take.empty()) return "no pose";
  return frames.first == frames.last ? std::to_string(frames.first)
                                     : std::to_string(frames.first) + ".." + std::to_string(frames.last);
}

// [SECTION] Poses

// One row per pose, neutral first; clicking a row selects the pose for editing and shows its frame.
void drawPoses(BasisPanelContext& context) {
  const Document& doc = context.document;
  const int shapes = static_cast<int>(doc.project.rig.shapes.size());
  const float rows_height = ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(std::min(shapes + 2, 9));
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersOuter;
  if (!ImGui::BeginTable("##basis", 3, flags, ImVec2(0.0f, rows_height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("pose");
  ImGui::TableSetupColumn("take");
  ImGui::TableSetupColumn("frame", ImGuiTableColumnFlags_WidthFixed, 64.0f * context.ui_scale);
  ImGui::TableHeadersRow();
  for (int pose = kNeutralPose; pose < shapes; ++pose) {
    const engine::BasisFrames frames = context.actions.basisPose(pose);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::PushID(pose);
    const std::string name = pose == kNeutralPose ? "neutral" : doc.project.rig.shapes[pose].name;
    if (ImGui::Selectable(name.c_str(), context.ui.selected_pose == pose, ImGuiSelectableFlags_SpanAllColumns))
      context.actions.selectBasisPose(pose);
    ImGui::PopID();
    ImGui::TableSetColumnIndex(1);
    if (frames.from_rig)
      ImGui::TextDisabled("(from the rig)");
    else
      ImGui::TextDisabled("%s", frames.take.filename().string().c_str());
    ImGui::TableSetColumnIndex(2);
    if (!frames.from_rig && frames.take.empty())
      ImGui::TextColored(kErrorColour, "%s", framesText(frames).c_str());
    else
      ImGui::TextUnformatted(framesText(frames).c_str());
  }
  ImGui::EndTable();
}

// [SECTION] Preview

// The frame's face markers seen along the axis with the least spread (the depth axis for a face).
void drawPreview(BasisPanelContext& context, const engine::BasisFrames& frames) {
  if (frames.take.empty()) return;
  const engine::Take* take = context.takes.get(frames.take);
  if (take == nullptr) {
    if (const engine::Status status = context.takes.status(frames.take); !status) {
      wrappedText(kErrorColour, status.text());
    } else {
      context.takes.request(frames.take);
      ImGui::TextDisabled("reading %s...", frames.take.filename().string().c_str());
    }
    return;
  }
  engine::TakeBinding binding;
  if (const engine::Status s =
          engine::bindTake(*take, frames.take.string(), context.document.project.face_markers, {}, binding);
      !s) {
    ImGui::TextColored(kErrorColour, "%s", s.text().c_str());
    return;
  }
  if (frames.first >= take->frameCount()) {
    ImGui::TextColored(kErrorColour, "frame %d is beyond the take's %d frames", frames.first, take->frameCount());
    return;
  }
  std::vector<Eigen::Vector3f> points;
  for (const int column : binding.face)
    if (take->present(frames.first, column)) points.push_back(take->position(frames.first, column));
  if (points.empty()) {
    ImGui::TextDisabled("no face marker is visible in frame %d", frames.first);
    return;
  }
  Eigen::Vector3f lo = points[0], hi = points[0];
  for (const Eigen::Vector3f& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  int depth = 0;
  (hi - lo).minCoeff(&depth);
  const int ax = depth == 0 ? 1 : 0, ay = depth == 2 ? 1 : 2;
  const float extent = std::max({hi[ax] - lo[ax], hi[ay] - lo[ay], 1e-6f});
  const float side = std::min(ImGui::GetContentRegionAvail().x, 220.0f * context.ui_scale);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##preview", ImVec2(side, side));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(24, 25, 28, 255), 3.0f);
  const float pad = 8.0f, scale = (side - 2.0f * pad) / extent;
  const float cx = 0.5f * (lo[ax] + hi[ax]), cy = 0.5f * (lo[ay] + hi[ay]);
  for (const Eigen::Vector3f& p : points)
    draw->AddCircleFilled(
        ImVec2(origin.x + 0.5f * side + (p[ax] - cx) * scale, origin.y + 0.5f * side - (p[ay] - cy) * scale),
        2.5f * context.ui_scale, IM_COL32(255, 190, 60, 255));
  ImGui::TextDisabled("%zu of %zu face markers, %s frame %d", points.size(), binding.face.size(),
                      frames.take.filename().string().c_str(), frames.first);
}

// [SECTION] Editor

void drawEditor(BasisPanelContext& context) {
  const Document& doc = context.document;
  StudioActions& actions = context.actions;
  BasisPanelUi& ui = context.ui;
  const float s = context.ui_scale;
  const int pose = ui.selected_pose;
  engine::BasisFrames frames = actions.basisPose(pose);
  // The take: any take the project knows (timeline takes and the basis takes, usually the training take).
  std::set<std::filesystem::path> known(doc.project.takes.begin(), doc.project.takes.end());
  known.insert(doc.project.basis_neutral.take);
  for (const auto& entry : doc.project.basis_shapes)
    known.insert(entry.second.take);
  known.erase(std::filesystem::path());
  ImGui::SetNextItemWidth(-60.0f * s);
  const std::string take_label = frames.from_rig       ? "(from the rig)"
                                 : frames.take.empty() ? "(none)"
                                                       : frames.take.filename().string();
  if (ImGui::BeginCombo("take", take_label.c_str())) {
    for (const std::filesystem::path& take : known)
      if (ImGui::Selectable(take.filename().string().c_str(), take == frames.take)) {
        engine::BasisFrames changed = frames;
        changed.take = take;
        changed.from_rig = false;
        actions.setBasisPose(pose, changed, "");
        actions.selectBasisPose(pose);
      }
    ImGui::EndCombo();
  }
  // Frames: applied (one undo step) when the field is left after an edit.
  ImGui::BeginDisabled(frames.from_rig); // a rig pose has no frames
  ImGui::SetNextItemWidth(90.0f * s);
  ImGui::InputInt("first", &ui.edit_first);
  const bool first_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90.0f * s);
  ImGui::InputInt("last", &ui.edit_last);
  const bool last_done = ImGui::IsItemDeactivatedAfterEdit();
  ImGui::EndDisabled();
  if (first_done || last_done) {
    engine::BasisFrames changed = frames;
    changed.first = ui.edit_first;
    // Editing only "first" of a single frame moves the frame; a range keeps its end.
    changed.last = first_done && frames.first == frames.last && !last_done ? ui.edit_first : ui.edit_last;
    if (actions.setBasisPose(pose, changed, "")) actions.selectBasisPose(pose);
  }
  const bool has_timeline = !context.timeline_take.empty() && context.clock.frameCount() > 0;
  ImGui::BeginDisabled(!has_timeline);
  if (ImGui::Button("Use current frame")) {
    if (actions.useCurrentFrame(pose)) actions.selectBasisPose(pose);
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Assign the timeline's frame %d of %s to this pose", context.clock.frame(),
                      context.timeline_take.empty() ? "-" : context.timeline_take.filename().string().c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(pose == kNeutralPose || frames.from_rig);
  if (ImGui::Button("From rig")) actions.usePoseFromRig(pose);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(pose == kNeutralPose
                          ? "The neutral must be a captured frame"
                          : "Take this pose from the rig: the neutral frame's markers plus the shape's "
                            "delta at each marker (needs every marker's UV). Undoable.");
  ImGui::SameLine();
  if (ImGui::Button("Show")) actions.selectBasisPose(pose);
  if (!ui.error.empty()) wrappedText(kErrorColour, ui.error);
  frames = actions.basisPose(pose);
  if (frames.from_rig) {
    ImGui::TextDisabled("from the rig: no frame to show");
    return;
  }
  const bool on_timeline = !context.timeline_take.empty() && context.timeline_take == frames.take;
  if (on_timeline)
    ImGui::TextDisabled("on the timeline: frame %d", frames.first);
  else
    drawPreview(context, frames);
}

// [SECTION] Suggest from take

void drawSuggestionControls(BasisPanelContext& context) {
  BasisPanelUi& ui = context.ui;
  ImGui::Separator();
  if (context.suggestion_job.running) {
    ImGui::ProgressBar(static_cast<float>(context.suggestion_job.progress), ImVec2(-1.0f, 0.0f),
                       "searching the takes...");
  } else {
    ImGui::BeginDisabled(context.document.project.takes.empty());
    if (ImGui::Button("Suggest from take")) context.actions.suggestBasis(ui.suggest_all_takes);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("Find where the actor holds each rig shape in %s (a range-of-motion take): each shape's marker "
                        "motion is predicted from the rig and matched against every stabilized frame. Needs the basis "
                        "neutral and every marker's UV.",
                        ui.suggest_all_takes ? "every take of the project" : "the timeline's take");
    ImGui::SameLine();
    ImGui::Checkbox("all takes", &ui.suggest_all_takes);
    if (context.has_suggestion && !ui.suggestion_window) {
      ImGui::SameLine();
      if (ImGui::SmallButton("Show")) ui.suggestion_window = true;
    }
  }
  if (!context.suggestion_error.empty()) wrappedText(kErrorColour, context.suggestion_error);
}

// [SECTION] Diagnostics

void drawDiagnostics(BasisPanelContext& context) {
  const BasisDiagnosticsView& diagnostics = context.diagnostics;
  if (!ImGui::TreeNodeEx("Diagnostics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushTextWrapPos(0.0f);
  if (!diagnostics.ready) {
    const bool missing = !context.document.project.shapesWithoutPose().empty();
    ImGui::TextDisabled(missing           ? "the basis diagnostics come once every shape has a pose"
                        : context.solving ? "waiting for the solve..."
                                          : "no diagnostics: the take is not solved");
  } else {
    if (diagnostics.warnings.empty()) ImGui::TextDisabled("no near-duplicate poses, no shapes sharing frames");
    for (const std::string& warning : diagnostics.warnings) {
      ImGui::Bullet();
      ImGui::TextColored(kWarningColour, "%s", warning.c_str());
    }
    ImGui::TextDisabled("marker layout:%s",
                        diagnostics.layout_report.empty() ? " every region observes every shape" : "");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Per region, the shapes whose pose barely moves the region's weighted markers: the region's "
                        "weights for them are not constrained by the data");
    for (const std::string& line : diagnostics.layout_report)
      ImGui::TextDisabled("  %s", line.c_str());
  }
  if (!diagnostics.head_fit_summary.empty())
    ImGui::TextColored(diagnostics.head_fit_over ? kWarningColour : ImGui::GetStyle().Colors[ImGuiCol_TextDisabled],
                       "%s", diagnostics.head_fit_summary.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TreePop();
}

} // namespace

void drawBasisPanel(BasisPanelContext& context) {
  const Document& doc = context.document;
  const int shapes = static_cast<int>(doc.project.rig.shapes.size());
  // Shapes without a pose load (to be completed here) but block the solve: say so above the list.
  if (const std::vector<std::string> missing = doc.project.shapesWithoutPose(); !missing.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kWarningColour,
                       "%zu of %d shapes have no pose: no solve until each has one. Give each a frame (Use current "
                       "frame), a suggestion (Suggest from take) or its pose from the rig (From rig).",
                       missing.size(), shapes);
    ImGui::PopTextWrapPos();
  }
  drawPoses(context);
  if (context.ui.selected_pose < kNeutralPose || context.ui.selected_pose >= shapes)
    ImGui::TextDisabled("click a pose to edit its frame");
  else
    drawEditor(context);
  drawSuggestionControls(context);
  drawDiagnostics(context);
}

} // namespace studio
