// Studio project panels: File menu items (Open, Open Recent, Save, Save As), the Basis and Markers panels, and the
// project dialogs (file browser, unsaved-changes guard, recovery offer).
#include <algorithm>
#include <cstdio>
#include <imgui.h>
#include <set>
#include <string>
#include <system_error>

#include "engine/solve/head_stabilizer.h"
#include "studio.h"

namespace studio {
namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);

const ImVec4 kWarningColour(1.0f, 0.75f, 0.3f, 1.0f);

std::string framesText(const engine::BasisFrames& frames) {
  if (frames.from_rig) return "rig";
  if (frames.take.empty()) return "no pose";
  return frames.first == frames.last ? std::to_string(frames.first)
                                     : std::to_string(frames.first) + ".." + std::to_string(frames.last);
}

} // namespace

void Studio::drawFileMenuItems() {
  ProjectUiState& ui = project_ui_;
  if (ImGui::MenuItem("Open...", "Ctrl+O")) showOpenDialog();
  if (ImGui::BeginMenu("Open Recent", !ui.recent.entries().empty())) {
    // Missing files stay listed (a disconnected drive may come back) but cannot be chosen.
    for (const std::filesystem::path& entry : ui.recent.entries()) {
      std::error_code ec;
      const bool exists = std::filesystem::is_regular_file(entry, ec);
      const std::string label = entry.filename().string() + "  " + entry.parent_path().string() +
                                (exists ? "" : "  (missing)") + "##" + entry.string();
      if (ImGui::MenuItem(label.c_str(), nullptr, false, exists)) requestOpen(entry);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Remove missing")) {
      ui.recent.pruneMissing();
      if (const engine::Status s = ui.recent.save(); !s)
        setError("could not update the recent projects list: " + s.text());
    }
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S", false, document_ != nullptr)) save();
  if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, document_ != nullptr)) showSaveAsDialog();
  ImGui::Separator();
  if (ImGui::MenuItem("Export...", nullptr, false, hasSolve() && !export_job_.running())) showExportDialog();
}

void Studio::drawBasis() {
  Document& doc = *document_;
  ProjectUiState& ui = project_ui_;
  const float s = options_.ui_scale;
  const int shapes = static_cast<int>(doc.project.rig.shapes.size());
  // Shapes without a pose load (to be completed here) but block the solve: say so above the list.
  const std::vector<std::string> missing = doc.project.shapesWithoutPose();
  if (!missing.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kWarningColour,
                       "%zu of %d shapes have no pose: no solve until each has one. Give each a frame (Use current "
                       "frame), a suggestion (Suggest from take) or its pose from the rig (From rig).",
                       missing.size(), shapes);
    ImGui::PopTextWrapPos();
  }
  // One row per pose, neutral first; clicking a row selects the pose for editing and shows its frame.
  const float rows_height = ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(std::min(shapes + 2, 9));
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersOuter;
  if (ImGui::BeginTable("##basis", 3, flags, ImVec2(0.0f, rows_height))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("pose");
    ImGui::TableSetupColumn("take");
    ImGui::TableSetupColumn("frame", ImGuiTableColumnFlags_WidthFixed, 64.0f * s);
    ImGui::TableHeadersRow();
    for (int pose = kNeutralPose; pose < shapes; ++pose) {
      const engine::BasisFrames frames = basisPose(pose);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::PushID(pose);
      const std::string name = pose == kNeutralPose ? "neutral" : doc.project.rig.shapes[pose].name;
      if (ImGui::Selectable(name.c_str(), ui.selected_pose == pose, ImGuiSelectableFlags_SpanAllColumns))
        selectBasisPose(pose);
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
  if (ui.selected_pose < kNeutralPose || ui.selected_pose >= shapes)
    ImGui::TextDisabled("click a pose to edit its frame");
  else
    drawBasisEditor();
  drawBasisSuggestionControls();
  drawBasisDiagnostics();
}

void Studio::drawBasisEditor() {
  Document& doc = *document_;
  ProjectUiState& ui = project_ui_;
  const float s = options_.ui_scale;
  const int pose = ui.selected_pose;
  engine::BasisFrames frames = basisPose(pose);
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
        setBasisPose(pose, changed);
        selectBasisPose(pose);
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
    if (setBasisPose(pose, changed)) selectBasisPose(pose);
  }
  const bool has_timeline = !timeline_take_.empty() && clock_.frameCount() > 0;
  ImGui::BeginDisabled(!has_timeline);
  if (ImGui::Button("Use current frame")) {
    if (useCurrentFrame(pose)) selectBasisPose(pose);
  }
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Assign the timeline's frame %d of %s to this pose", clock_.frame(),
                      timeline_take_.empty() ? "-" : timeline_take_.filename().string().c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(pose == kNeutralPose || frames.from_rig);
  if (ImGui::Button("From rig")) usePoseFromRig(pose);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(pose == kNeutralPose
                          ? "The neutral must be a captured frame"
                          : "Take this pose from the rig: the neutral frame's markers plus the shape's "
                            "delta at each marker (needs every marker's UV). Undoable.");
  ImGui::SameLine();
  if (ImGui::Button("Show")) selectBasisPose(pose);
  if (!ui.basis_error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", ui.basis_error.c_str());
    ImGui::PopTextWrapPos();
  }
  frames = basisPose(pose);
  if (frames.from_rig) {
    ImGui::TextDisabled("from the rig: no frame to show");
    return;
  }
  const bool on_timeline = !timeline_take_.empty() && timeline_take_ == frames.take;
  if (on_timeline)
    ImGui::TextDisabled("on the timeline: frame %d", frames.first);
  else
    drawBasisPreview(frames);
}

void Studio::drawBasisPreview(const engine::BasisFrames& frames) {
  if (frames.take.empty()) return;
  ProjectUiState& ui = project_ui_;
  const Document& doc = *document_;
  const engine::Take* take = ui.takes.get(frames.take);
  if (take == nullptr) {
    if (const engine::Status status = ui.takes.status(frames.take); !status) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kErrorColour, "%s", status.text().c_str());
      ImGui::PopTextWrapPos();
    } else {
      ui.takes.request(frames.take);
      ImGui::TextDisabled("reading %s...", frames.take.filename().string().c_str());
    }
    return;
  }
  engine::TakeBinding binding;
  if (const engine::Status s = engine::bindTake(*take, frames.take.string(), doc.project.face_markers, {}, binding);
      !s) {
    ImGui::TextColored(kErrorColour, "%s", s.text().c_str());
    return;
  }
  if (frames.first >= take->frameCount()) {
    ImGui::TextColored(kErrorColour, "frame %d is beyond the take's %d frames", frames.first, take->frameCount());
    return;
  }
  // The frame's face markers seen along the axis with the least spread (the depth axis for a face).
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
  const float side = std::min(ImGui::GetContentRegionAvail().x, 220.0f * options_.ui_scale);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##preview", ImVec2(side, side));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(24, 25, 28, 255), 3.0f);
  const float pad = 8.0f, scale = (side - 2.0f * pad) / extent;
  const float cx = 0.5f * (lo[ax] + hi[ax]), cy = 0.5f * (lo[ay] + hi[ay]);
  for (const Eigen::Vector3f& p : points)
    draw->AddCircleFilled(
        ImVec2(origin.x + 0.5f * side + (p[ax] - cx) * scale, origin.y + 0.5f * side - (p[ay] - cy) * scale),
        2.5f * options_.ui_scale, IM_COL32(255, 190, 60, 255));
  ImGui::TextDisabled("%zu of %zu face markers, %s frame %d", points.size(), binding.face.size(),
                      frames.take.filename().string().c_str(), frames.first);
}

void Studio::drawMarkers() {
  Document& doc = *document_;
  ProjectUiState& ui = project_ui_;
  int with_uv = 0;
  for (const std::string& name : doc.project.face_markers)
    with_uv += doc.project.marker_uv.count(name) != 0 ? 1 : 0;
  ImGui::TextDisabled("%zu face markers, %d with a UV", doc.project.face_markers.size(), with_uv);
  if (ui.placement.running()) {
    ImGui::ProgressBar(static_cast<float>(ui.placement.progress()), ImVec2(-1.0f, 0.0f), "placing markers...");
  } else {
    if (ImGui::Button("Place markers")) placeMarkers();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Align the basis neutral frame's markers to the mesh (automatic start + ICP) and set every "
                        "marker's UV. Undoable.");
  }
  if (!ui.placement_summary.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", ui.placement_summary.c_str());
    ImGui::PopTextWrapPos();
  }
}

void Studio::drawProjectDialogs() {
  ProjectUiState& ui = project_ui_;
  if (const std::optional<std::filesystem::path> chosen = ui.browser.draw(options_.ui_scale)) {
    if (ui.browser.mode() == FileBrowser::Mode::kOpen)
      requestOpen(*chosen);
    else if (ui.browser.mode() == FileBrowser::Mode::kExport)
      exportTake(*chosen);
    else
      saveAs(*chosen);
  }
  if (!options_.popups) return; // tests answer through resolveGuard / recoverMasks / discardRecovery
  if (ui.guard != GuardAction::kNone && ui.guard_popup) {
    ImGui::OpenPopup("Unsaved changes");
    ui.guard_popup = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const bool quitting = ui.guard == GuardAction::kQuit;
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f); // full paths can be long
    ImGui::TextUnformatted(guardQuestion().c_str());
    ImGui::PopTextWrapPos();
    GuardChoice choice = GuardChoice::kCancel;
    bool answered = false;
    if (ImGui::Button(quitting ? "Save and quit" : "Save and open")) answered = true, choice = GuardChoice::kSave;
    ImGui::SameLine();
    if (ImGui::Button(quitting ? "Quit without saving" : "Discard changes"))
      answered = true, choice = GuardChoice::kDiscard;
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ui.guard == GuardAction::kNone) answered = true, choice = GuardChoice::kCancel;
    if (answered) {
      resolveGuard(choice);
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (ui.recovery_offered && ui.recovery_popup) {
    ImGui::OpenPopup("Recover unsaved masks");
    ui.recovery_popup = false;
  }
  if (ImGui::BeginPopupModal("Recover unsaved masks", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Masks painted after the last save were autosaved and never saved:");
    ImGui::TextDisabled("%s", ui.recovery_file.string().c_str());
    bool close = !ui.recovery_offered;
    if (ImGui::Button("Recover unsaved masks")) {
      recoverMasks();
      close = true;
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      discardRecovery();
      close = true;
    }
    if (close) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

} // namespace studio
