// Studio basis tools: "Suggest from take" (engine::suggestBasisFromTakes on a worker), accepting and rejecting its
// rows (undoable), jumping the timeline to a hold, and the reports derived from each solve: the basis diagnostics
// (engine::setupWarnings, engine::observationReport) and the head-marker fit (engine::takeHeadFit). The panels for
// them are panels/basis_panel.cpp and panels/suggested_basis_window.cpp.
#include <algorithm>
#include <map>

#include "engine/solve/retarget_warnings.h"
#include "studio.h"

namespace studio {
namespace {

// The rig index of a shape name, -1 when the rig has none.
int shapeIndex(const engine::Project& project, const std::string& name) {
  for (size_t i = 0; i < project.rig.shapes.size(); ++i)
    if (project.rig.shapes[i].name == name) return static_cast<int>(i);
  return -1;
}

} // namespace

// [SECTION] Suggest from take

bool Studio::suggestBasis(bool all_takes) {
  if (!document_) return false;
  ProjectUiState& ui = project_ui_;
  const Document& doc = *document_;
  auto fail = [&](const std::string& text) {
    ui.suggestion_error = text;
    setError(text);
    return false;
  };
  if (ui.suggestion_job.running()) return fail(doc.project.file.string() + ": a basis suggestion is already running");
  std::vector<std::filesystem::path> takes;
  if (all_takes)
    takes = doc.project.takes;
  else if (!timeline_take_.empty())
    takes = {timeline_take_};
  if (takes.empty()) return fail(doc.project.file.string() + ": takes: the project lists no take to search");
  ui.suggestion_error.clear();
  ui.suggest_all_takes = all_takes;
  return ui.suggestion_job.start(doc.project, doc.rig, takes, doc.project_revision);
}

void Studio::pollSuggestion() {
  ProjectUiState& ui = project_ui_;
  BasisSuggestionResult result;
  if (!ui.suggestion_job.takeResult(result)) return;
  if (!result.status) {
    ui.suggestion.reset();
    ui.suggestion_error = "suggest from take: " + result.status.text();
    setError(ui.suggestion_error);
    return;
  }
  ui.suggestion_rejected.assign(result.suggestion.shapes.size(), false);
  ui.suggestion = std::move(result.suggestion);
  ui.suggestion_window = true;
}

bool Studio::suggestionAccepted(int row) const {
  const ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.suggestion || row < 0 || row >= static_cast<int>(ui.suggestion->shapes.size())) return false;
  const engine::ShapeSuggestion& shape = ui.suggestion->shapes[row];
  if (!shape.best.valid()) return false;
  const auto it = document_->project.basis_shapes.find(ui.suggestion->shape_names[row]);
  return it != document_->project.basis_shapes.end() && it->second == engine::suggestedPose(*ui.suggestion, shape.best);
}

bool Studio::suggestionRejected(int row) const {
  const ProjectUiState& ui = project_ui_;
  return row >= 0 && row < static_cast<int>(ui.suggestion_rejected.size()) && ui.suggestion_rejected[row];
}

bool Studio::acceptSuggestion(int row) {
  ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.suggestion || row < 0 || row >= static_cast<int>(ui.suggestion->shapes.size())) return false;
  const engine::ShapeSuggestion& shape = ui.suggestion->shapes[row];
  const std::string& name = ui.suggestion->shape_names[row];
  const int pose = shapeIndex(document_->project, name);
  if (!shape.best.valid() || pose < 0) {
    setError("suggested basis: \"" + name + "\" has no match to accept");
    return false;
  }
  ui.suggestion_rejected[row] = false;
  return setBasisPose(pose, engine::suggestedPose(*ui.suggestion, shape.best), "Accept suggested " + name);
}

void Studio::rejectSuggestion(int row) {
  if (row >= 0 && row < static_cast<int>(project_ui_.suggestion_rejected.size()))
    project_ui_.suggestion_rejected[row] = true;
}

int Studio::acceptConfidentSuggestions() {
  ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.suggestion) return 0;
  std::map<std::string, engine::BasisFrames> poses;
  for (size_t row = 0; row < ui.suggestion->shapes.size(); ++row) {
    const engine::ShapeSuggestion& shape = ui.suggestion->shapes[row];
    if (!shape.confident || ui.suggestion_rejected[row] || suggestionAccepted(static_cast<int>(row))) continue;
    poses[ui.suggestion->shape_names[row]] = engine::suggestedPose(*ui.suggestion, shape.best);
  }
  const int accepted = static_cast<int>(poses.size());
  if (accepted == 0) return 0;
  // All of them one undo step.
  const std::string label = "Accept " + std::to_string(accepted) + " suggested pose" + (accepted == 1 ? "" : "s");
  if (const engine::Status status = document_->setBasisShapes(poses, label); !status) {
    setError(status.text());
    return 0;
  }
  return accepted;
}

bool Studio::jumpToSuggestion(int row, int runner_up) {
  ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.suggestion || row < 0 || row >= static_cast<int>(ui.suggestion->shapes.size())) return false;
  const engine::ShapeSuggestion& shape = ui.suggestion->shapes[row];
  if (runner_up >= static_cast<int>(shape.runner_ups.size())) return false;
  const engine::BasisHold& hold = runner_up < 0 ? shape.best : shape.runner_ups[runner_up];
  if (!hold.valid() || hold.take < 0 || hold.take >= static_cast<int>(ui.suggestion->takes.size())) return false;
  const std::filesystem::path& take = ui.suggestion->takes[hold.take].path;
  const std::vector<std::filesystem::path> takes = timelineTakes(document_->project);
  const auto it = std::find(takes.begin(), takes.end(), take);
  if (it == takes.end()) {
    setError(take.string() + ": the take is not one of the timeline's takes; the timeline cannot show it");
    return false;
  }
  const int index = static_cast<int>(it - takes.begin());
  if (index == take_index_ && clock_take_ == take) {
    clock_.seek(hold.first);
    return true;
  }
  // Another take: it is read (and solved) first; pollSolve seeks when it lands.
  ui.jump_take = take;
  ui.jump_frame = hold.first;
  if (index != take_index_) selectTake(index);
  return true;
}

// [SECTION] Reports of a solve

const std::vector<float>& Studio::headFit() const {
  static const std::vector<float> kNone;
  return solve_ ? solve_->head_rms : kNone;
}

void Studio::updateSolveReports() {
  ProjectUiState& ui = project_ui_;
  ui.diagnostics_ready = false;
  ui.basis_warnings.clear();
  ui.layout_report.clear();
  ui.head_fit = engine::headFitStats(headFit());
  ui.head_fit_summary = headFit().empty() ? std::string() : engine::headFitSummary(ui.head_fit);
  if (!document_ || !solve_ || !solve_->status.ok() || !solve_->setup) return;
  // The set-up holds the basis and the live marker weights the solve used: the masks as painted.
  const engine::RetargetSetup& setup = *solve_->setup;
  ui.basis_warnings = engine::setupWarnings(document_->project, setup);
  ui.layout_report = engine::observationReport(engine::setupDiagnostics(document_->project, setup), setup.shape_names,
                                               setup.region_names);
  ui.diagnostics_ready = true;
}

} // namespace studio
