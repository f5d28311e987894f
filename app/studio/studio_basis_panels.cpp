// Studio basis panels: the "Suggest from take" controls of the Basis panel and the "Suggested basis" window (scores,
// runner-ups, warnings, jump, accept/reject), the basis diagnostics section, and the head-marker fit strip under the
// timeline's scrub bar. The logic is in studio_basis.cpp.
//
// [SECTION] Suggest from take
// [SECTION] Suggested basis window
// [SECTION] Diagnostics
// [SECTION] Head-fit strip
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>
#include <limits>
#include <string>
#include <vector>

#include "studio.h"

namespace studio {
namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kWarningColour(1.0f, 0.75f, 0.3f, 1.0f);
const ImVec4 kGoodColour(0.5f, 0.85f, 0.5f, 1.0f);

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

} // namespace

// [SECTION] Suggest from take

void Studio::drawBasisSuggestionControls() {
  ProjectUiState& ui = project_ui_;
  const Document& doc = *document_;
  ImGui::Separator();
  if (ui.suggestion_job.running()) {
    ImGui::ProgressBar(static_cast<float>(ui.suggestion_job.progress()), ImVec2(-1.0f, 0.0f), "searching the takes...");
  } else {
    ImGui::BeginDisabled(doc.project.takes.empty());
    if (ImGui::Button("Suggest from take")) suggestBasis(ui.suggest_all_takes);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("Find where the actor holds each rig shape in %s (a range-of-motion take): each shape's marker "
                        "motion is predicted from the rig and matched against every stabilized frame. Needs the basis "
                        "neutral and every marker's UV.",
                        ui.suggest_all_takes ? "every take of the project" : "the timeline's take");
    ImGui::SameLine();
    ImGui::Checkbox("all takes", &ui.suggest_all_takes);
    if (ui.suggestion && !ui.suggestion_window) {
      ImGui::SameLine();
      if (ImGui::SmallButton("Show")) ui.suggestion_window = true;
    }
  }
  if (!ui.suggestion_error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kErrorColour, "%s", ui.suggestion_error.c_str());
    ImGui::PopTextWrapPos();
  }
}

// [SECTION] Suggested basis window

void Studio::drawSuggestionWindow() {
  ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.suggestion || !ui.suggestion_window) return;
  const float s = options_.ui_scale;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowSize(ImVec2(640.0f * s, 380.0f * s), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin("Suggested basis", &ui.suggestion_window, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const engine::TakeBasisSuggestion& suggestion = *ui.suggestion;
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
  if (ImGui::Button("Accept all confident")) acceptConfidentSuggestions();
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
    for (size_t r = 0; r < suggestion.shapes.size(); ++r) {
      const int row = static_cast<int>(r);
      const engine::ShapeSuggestion& shape = suggestion.shapes[r];
      ImGui::PushID(row);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(suggestion.shape_names[r].c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::BeginDisabled(!shape.best.valid());
      if (ImGui::SmallButton((holdText(suggestion, shape.best) + "##go").c_str())) jumpToSuggestion(row);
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
        std::snprintf(label, sizeof label, "%s (%.2f)##runner%zu", holdText(suggestion, runner).c_str(), runner.score,
                      i);
        if (i > 0) ImGui::SameLine();
        if (ImGui::SmallButton(label)) jumpToSuggestion(row, static_cast<int>(i));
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
      if (suggestionAccepted(row)) {
        ImGui::TextColored(kGoodColour, "accepted");
      } else {
        ImGui::BeginDisabled(!shape.best.valid());
        if (ImGui::SmallButton("Accept")) acceptSuggestion(row);
        ImGui::EndDisabled();
        ImGui::SameLine();
        if (suggestionRejected(row))
          ImGui::TextDisabled("rejected");
        else if (ImGui::SmallButton("Reject"))
          rejectSuggestion(row);
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

// [SECTION] Diagnostics

void Studio::drawBasisDiagnostics() {
  const ProjectUiState& ui = project_ui_;
  if (!ImGui::TreeNodeEx("Diagnostics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushTextWrapPos(0.0f);
  if (!ui.diagnostics_ready) {
    const bool missing = !document_->project.shapesWithoutPose().empty();
    ImGui::TextDisabled(missing                ? "the basis diagnostics come once every shape has a pose"
                        : solve_job_.running() ? "waiting for the solve..."
                                               : "no diagnostics: the take is not solved");
  } else {
    if (ui.basis_warnings.empty()) ImGui::TextDisabled("no near-duplicate poses, no shapes sharing frames");
    for (const std::string& warning : ui.basis_warnings) {
      ImGui::Bullet();
      ImGui::TextColored(kWarningColour, "%s", warning.c_str());
    }
    ImGui::TextDisabled("marker layout:%s", ui.layout_report.empty() ? " every region observes every shape" : "");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Per region, the shapes whose pose barely moves the region's weighted markers: the region's "
                        "weights for them are not constrained by the data");
    for (const std::string& line : ui.layout_report)
      ImGui::TextDisabled("  %s", line.c_str());
  }
  if (!ui.head_fit_summary.empty())
    ImGui::TextColored(ui.head_fit.over_frames > 0 ? kWarningColour : ImGui::GetStyle().Colors[ImGuiCol_TextDisabled],
                       "%s", ui.head_fit_summary.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TreePop();
}

// [SECTION] Head-fit strip

void Studio::drawHeadFitStrip(const glm::vec2& size) {
  const std::vector<float>& rms = headFit();
  const engine::HeadFitStats& stats = project_ui_.head_fit;
  const int frames = static_cast<int>(rms.size());
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##headfit", ImVec2(size.x, size.y));
  const bool hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActive() && frames > 1) {
    const float t = (ImGui::GetIO().MousePos.x - origin.x) / std::max(size.x, 1.0f);
    clock_.seek(static_cast<int>(std::lround(t * (frames - 1))));
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, end, IM_COL32(20, 21, 24, 255), 2.0f);
  if (frames <= 1) return;
  // The scale keeps the threshold in view: the curve fills the strip only when frames go well past it.
  const double top = std::max(1.5 * stats.threshold_mm, 1.1 * stats.max_mm);
  auto frameX = [&](double f) { return origin.x + static_cast<float>(f / (frames - 1)) * size.x; };
  auto valueY = [&](double mm) {
    return end.y - 2.0f - static_cast<float>(std::clamp(mm / top, 0.0, 1.0)) * (size.y - 4.0f);
  };
  for (const auto& [first, last] : stats.over_runs)
    draw->AddRectFilled(ImVec2(frameX(first) - 0.5f, origin.y), ImVec2(frameX(last) + 0.5f, end.y),
                        IM_COL32(200, 70, 60, 70));
  draw->AddLine(ImVec2(origin.x, valueY(stats.threshold_mm)), ImVec2(end.x, valueY(stats.threshold_mm)),
                IM_COL32(230, 90, 70, 200), 1.0f);
  // One point per 2 pixels, each the largest value of its frames (spikes stay visible); NaN frames break the line.
  const int buckets = std::max(2, static_cast<int>(size.x / 2.0f));
  const int step = std::max(1, (frames + buckets - 1) / buckets);
  std::vector<ImVec2> points;
  auto flush = [&] {
    if (points.size() > 1)
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(120, 200, 230, 230), ImDrawFlags_None,
                        1.0f);
    points.clear();
  };
  for (int f = 0; f < frames; f += step) {
    float peak = std::numeric_limits<float>::quiet_NaN();
    for (int g = f; g < std::min(frames, f + step); ++g)
      if (std::isfinite(rms[g]) && !(rms[g] <= peak)) peak = rms[g];
    if (!std::isfinite(peak)) {
      flush();
      continue;
    }
    points.push_back(ImVec2(frameX(f + 0.5 * (step - 1)), valueY(peak)));
  }
  flush();
  const float x = frameX(clock_.frame());
  draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(255, 190, 60, 200), 1.0f);
  if (hovered) {
    const float t = (ImGui::GetIO().MousePos.x - origin.x) / std::max(size.x, 1.0f);
    const int f = std::clamp(static_cast<int>(std::lround(t * (frames - 1))), 0, frames - 1);
    char value[64];
    if (std::isfinite(rms[f]))
      std::snprintf(value, sizeof value, "frame %d: %.2f mm", f, rms[f]);
    else
      std::snprintf(value, sizeof value, "frame %d: not aligned", f);
    ImGui::SetTooltip("%s\n%s\nthreshold %.1f mm: %d frame%s over%s", project_ui_.head_fit_summary.c_str(), value,
                      stats.threshold_mm, stats.over_frames, stats.over_frames == 1 ? "" : "s",
                      stats.over_runs.empty() ? "" : (" (" + engine::frameRunsText(stats.over_runs) + ")").c_str());
  }
}

} // namespace studio
