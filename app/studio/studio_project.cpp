// Studio project handling: the unsaved-changes guard, recent projects, mask autosave and recovery, basis edits and
// Place markers. The panels and dialogs for them are in panels/ (project_panel, basis_panel, markers_panel,
// project_dialogs).
#include <algorithm>
#include <cstdio>
#include <system_error>

#include "config_directory.h"
#include "engine/mask/mask_recovery.h"
#include "studio.h"

namespace studio {

engine::Status ProjectUiState::loadConfig() {
  if (config_loaded) return engine::Status::success();
  config_loaded = true;
  config_dir = configDirectory();
  if (config_dir.empty()) return engine::Status::success(); // no HOME: nothing is remembered, nothing to complain about
  recent = RecentProjects(config_dir / "recent.json");
  // the consequence first, then the list's "file: problem"
  if (const engine::Status status = recent.load(); !status)
    return engine::Status::failure("", "the recent projects list is ignored: " + status.text());
  return engine::Status::success();
}

// [SECTION] Open, save, guard

void Studio::handlePendingOpen() {
  if (!pending_open_) return;
  const std::filesystem::path path = *pending_open_;
  pending_open_.reset();
  const bool unguarded = project_ui_.open_unguarded;
  project_ui_.open_unguarded = false;
  if (!unguarded && document_ && document_->undo.isModified()) {
    project_ui_.guard = GuardAction::kOpen;
    project_ui_.guard_open = path;
    project_ui_.guard_popup = true;
    return;
  }
  openProject(path);
}

void Studio::resolveGuard(GuardChoice choice) {
  ProjectUiState& ui = project_ui_;
  const GuardAction action = ui.guard;
  if (action == GuardAction::kNone) return;
  ui.guard = GuardAction::kNone;
  if (choice == GuardChoice::kCancel) {
    ui.guard_open.clear();
    return;
  }
  if (choice == GuardChoice::kSave && !save()) {
    ui.guard_open.clear(); // the save error is shown; the user decides again
    return;
  }
  // Discarding on purpose: the autosaved masks must not be offered again.
  if (choice == GuardChoice::kDiscard) removeRecoveryFile();
  if (action == GuardAction::kQuit) {
    quit_ = true;
  } else {
    pending_open_ = ui.guard_open;
    ui.open_unguarded = true;
    ui.guard_open.clear();
  }
}

std::string Studio::guardQuestion() const {
  const ProjectUiState& ui = project_ui_;
  if (ui.guard == GuardAction::kNone) return {};
  const std::string open = document_ ? document_->project.file.string() : std::string("The project");
  if (ui.guard == GuardAction::kQuit) return "Save the changes to " + open + " before quitting?";
  return "Save the changes to " + open + " before opening " + ui.guard_open.string() + "?";
}

void Studio::showOpenDialog() {
  project_ui_.browser.open(FileBrowser::Mode::kOpen,
                           document_ ? document_->project.file.parent_path() : std::filesystem::path());
}

void Studio::showSaveAsDialog() {
  if (!document_) return;
  project_ui_.browser.open(FileBrowser::Mode::kSave, document_->project.file);
}

void Studio::showExportDialog() {
  if (!document_ || !solve_) return;
  // Suggest the take's name as a glTF beside the project; the typed extension picks the format.
  const std::filesystem::path take = solve_->take_file.stem();
  project_ui_.browser.open(FileBrowser::Mode::kExport,
                           document_->project.file.parent_path() / (take.string() + ".glb"));
}

void Studio::rememberRecent(const std::filesystem::path& path) {
  ProjectUiState& ui = project_ui_;
  if (!options_.keep_user_state) ui.config_loaded = true; // leaves config_dir empty: nothing is kept
  if (const engine::Status s = ui.loadConfig(); !s) setError(s.text());
  if (ui.config_dir.empty()) return;
  ui.recent.add(path);
  if (const engine::Status status = ui.recent.save(); !status)
    setError("could not update the recent projects list: " + status.text());
}

void Studio::afterOpen() {
  ProjectUiState& ui = project_ui_;
  const Document& doc = *document_;
  rememberRecent(doc.project.file);
  ui.selected_pose = -2;
  ui.basis_error.clear();
  ui.placement_summary.clear();
  // Shapes without a pose are what the user does next: show the Basis panel with its notice.
  ui.open_basis_panel = !doc.project.shapesWithoutPose().empty();
  ui.suggestion.reset();
  ui.suggestion_rejected.clear();
  ui.suggestion_error.clear();
  ui.suggestion_window = false;
  ui.jump_take.clear();
  ui.jump_frame = -1;
  ui.seen_project_revision = doc.project_revision;
  ui.setup_stale = false;
  ui.dirty_seconds = 0.0;
  ui.autosaved_revision = 0;
  ui.recovery_written = false;
  ui.recovery_offered = false;
  ui.recovery_file = engine::maskRecoveryPath(ui.config_dir, doc.project.file);
  // A recovery file newer than the project holds mask edits that were never saved (a crash, a killed session).
  std::error_code ec, project_ec;
  if (!ui.recovery_file.empty() && std::filesystem::is_regular_file(ui.recovery_file, ec)) {
    const auto recovery_time = std::filesystem::last_write_time(ui.recovery_file, ec);
    const auto project_time = std::filesystem::last_write_time(doc.project.file, project_ec);
    if (!ec && !project_ec && recovery_time > project_time) {
      ui.recovery_offered = true;
      ui.recovery_popup = true;
    }
  }
}

void Studio::afterSave(const std::filesystem::path& old_file) {
  ProjectUiState& ui = project_ui_;
  // The saved masks supersede the autosaved ones, under the old name and under the new one.
  removeRecoveryFile();
  const std::filesystem::path new_file = document_->project.file;
  if (new_file != old_file) {
    ui.recovery_file = engine::maskRecoveryPath(ui.config_dir, new_file);
    removeRecoveryFile();
  }
  rememberRecent(new_file);
}

void Studio::stopProjectJobs() {
  ProjectUiState& ui = project_ui_;
  // The placement cannot be interrupted (engine::placeMarkers has no cancel); its result belongs to the old project.
  ui.placement.wait();
  MarkerPlacementResult dropped;
  ui.placement.takeResult(dropped);
  ui.autosave.wait();
  ui.autosave.takeResult();
  // The suggestion cannot be interrupted either (engine::suggestBasisFromTakes has no cancel).
  ui.suggestion_job.wait();
  BasisSuggestionResult suggestion;
  ui.suggestion_job.takeResult(suggestion);
  ui.takes.clear();
  ui.guard = GuardAction::kNone;
  ui.guard_open.clear();
  ui.recovery_offered = false;
  ui.recovery_file.clear();
}

// [SECTION] Autosave and recovery

void Studio::removeRecoveryFile() {
  ProjectUiState& ui = project_ui_;
  ui.autosave.wait(); // a write in flight would bring the file back
  ui.autosave.takeResult();
  std::error_code ec;
  if (!ui.recovery_file.empty()) std::filesystem::remove(ui.recovery_file, ec);
  ui.recovery_written = false;
  ui.recovery_offered = false;
  ui.autosaved_revision = 0;
  ui.dirty_seconds = 0.0;
}

void Studio::tickAutosave(double seconds) {
  ProjectUiState& ui = project_ui_;
  if (std::optional<engine::Status> result = ui.autosave.takeResult(); result && !*result)
    setError("autosave failed: " + result->text());
  // While a recovery is offered, autosaving would overwrite the masks the user may still want back.
  if (!document_ || ui.recovery_file.empty() || options_.autosave_seconds <= 0.0 || ui.recovery_offered) return;
  const Document& doc = *document_;
  if (!doc.undo.isModified()) {
    // Undone back to the saved state: nothing left to recover.
    if (ui.recovery_written && !ui.autosave.running()) removeRecoveryFile();
    ui.dirty_seconds = 0.0;
    return;
  }
  if (doc.undo.revision() == ui.autosaved_revision) {
    ui.dirty_seconds = 0.0;
    return;
  }
  ui.dirty_seconds += seconds;
  // Only between strokes, a consistent state; the timer keeps running until the stroke ends.
  if (ui.dirty_seconds < options_.autosave_seconds || paint_.stroking() || ui.autosave.running()) return;
  if (ui.autosave.start(ui.recovery_file, doc.project.file, doc.masks)) {
    ui.autosaved_revision = doc.undo.revision();
    ui.recovery_written = true;
    ui.dirty_seconds = 0.0;
  }
}

bool Studio::waitForAutosave(double seconds) {
  return project_ui_.autosave.wait(seconds);
}

bool Studio::recoverMasks() {
  ProjectUiState& ui = project_ui_;
  if (!document_ || !ui.recovery_offered || paint_.stroking()) return false;
  Document& doc = *document_;
  std::filesystem::path project;
  engine::MaskSet masks;
  // A recovery that fails is not offered again (the file stays for inspection until the next save).
  if (const engine::Status status = engine::readMaskRecovery(ui.recovery_file, project, masks); !status) {
    ui.recovery_offered = false;
    setError("could not recover the masks: " + status.text());
    return false;
  }
  std::error_code ec;
  const std::filesystem::path ours = std::filesystem::absolute(doc.project.file, ec).lexically_normal();
  if (project != ours) {
    ui.recovery_offered = false;
    setError(ui.recovery_file.string() + ": holds the masks of " + project.string() + ", not of " + ours.string());
    return false;
  }
  if (masks.width() != doc.masks.width() || masks.height() != doc.masks.height()) {
    ui.recovery_offered = false;
    setError(ui.recovery_file.string() + ": the recovered masks are " + std::to_string(masks.width()) + "x" +
             std::to_string(masks.height()) + " but the project's are " + std::to_string(doc.masks.width()) + "x" +
             std::to_string(doc.masks.height()));
    return false;
  }
  // One undo step to the autosaved masks; the document stays unsaved and the file stays until a save. The regions
  // whose files could not be read keep them: the recovery holds what this project had, not new paint for them.
  if (const engine::Status status = doc.replaceMasks(std::move(masks), "Recover masks", true); !status) {
    ui.recovery_offered = false;
    setError(ui.recovery_file.string() + ": " + status.message);
    return false;
  }
  syncRegionUi();
  ui.recovery_offered = false;
  ui.recovery_written = true;
  ui.autosaved_revision = doc.undo.revision(); // the file already holds exactly these masks
  return true;
}

void Studio::discardRecovery() {
  removeRecoveryFile();
}

// [SECTION] Per frame

void Studio::tickProjectHandling(double seconds) {
  if (!options_.keep_user_state) project_ui_.config_loaded = true; // leaves config_dir empty: nothing is kept
  if (const engine::Status s = project_ui_.loadConfig(); !s) setError(s.text());
  if (!document_) return;
  ProjectUiState& ui = project_ui_;
  Document& doc = *document_;
  pollSuggestion();
  MarkerPlacementResult placed;
  if (ui.placement.takeResult(placed)) {
    if (!placed.status) {
      setError("place markers: " + placed.status.text());
      ui.placement_summary = "placement failed";
    } else if (const engine::Status status = doc.applyMarkerPlacement(placed.face_markers, placed.placement); !status) {
      setError(status.text());
    } else {
      // The distances are in the mesh's units (the rig OBJ's, not the take's millimetres): say so, and what that
      // is against the head.
      char text[200];
      std::snprintf(text, sizeof text,
                    "placed %zu markers: RMS %.3g mesh units (%.2g%% of the head's size) to the surface, %d ICP "
                    "iterations",
                    placed.face_markers.size(), placed.placement.rms,
                    100.0 * placed.placement.rms / std::max(static_cast<double>(doc.headSize()), 1e-12),
                    placed.placement.iterations);
      ui.placement_summary = text;
    }
  }
  // A basis or marker edit (or its undo): the session rebuilt the marker cells and m_k(q) (the views follow its
  // revisions); rebuild the retarget setup, then re-solve.
  if (doc.project_revision != ui.seen_project_revision) {
    ui.seen_project_revision = doc.project_revision;
    // A basis edit can add or drop a basis take from the timeline's list: keep the take on the timeline.
    const std::vector<std::filesystem::path> takes = timelineTakes(doc.project);
    const auto at = std::find(takes.begin(), takes.end(), timeline_take_);
    if (at != takes.end())
      take_index_ = static_cast<int>(at - takes.begin());
    else if (!takes.empty())
      selectTake(0);
    // The Basis panel's frame fields show the selected pose as it is now (an undo of "Use current frame" too).
    if (ui.selected_pose >= kNeutralPose) {
      const engine::BasisFrames frames = basisPose(ui.selected_pose);
      ui.edit_first = frames.first;
      ui.edit_last = frames.last;
    }
    ui.setup_stale = true;
    resolve_pending_ = true;
  }
  tickAutosave(seconds);
}

// [SECTION] Basis

engine::BasisFrames Studio::basisPose(int pose) const {
  return document_ ? document_->basisPose(pose) : engine::BasisFrames{};
}

bool Studio::setBasisPose(int pose, const engine::BasisFrames& frames, const std::string& label) {
  if (!document_) return false;
  ProjectUiState& ui = project_ui_;
  // The take's length, when known: the timeline's take (also after a solve of it failed), or a take the panel has read.
  int frame_count = -1;
  if (!frames.from_rig) {
    if (solve_ && solve_->status.ok() && solve_->take_file == frames.take) frame_count = solve_->frame_count;
    if (frame_count < 0 && !clock_take_.empty() && clock_take_ == frames.take) frame_count = clock_.frameCount();
    if (const engine::Take* take = ui.takes.get(frames.take)) frame_count = take->frameCount();
  }
  if (const engine::Status status = document_->setBasisPose(pose, frames, frame_count, label); !status) {
    ui.basis_error = status.text();
    setError(ui.basis_error);
    return false;
  }
  ui.basis_error.clear();
  if (ui.selected_pose == pose && !frames.from_rig) {
    ui.edit_first = frames.first;
    ui.edit_last = frames.last;
  }
  return true;
}

bool Studio::useCurrentFrame(int pose) {
  if (!document_) return false;
  if (timeline_take_.empty()) {
    project_ui_.basis_error = "the project has no take on the timeline";
    setError(project_ui_.basis_error);
    return false;
  }
  if (clock_.frameCount() == 0) {
    project_ui_.basis_error = timeline_take_.string() + ": the take is not loaded yet (wait for the solve)";
    setError(project_ui_.basis_error);
    return false;
  }
  const int frame = clock_.frame();
  return setBasisPose(pose, {timeline_take_, frame, frame});
}

void Studio::selectBasisPose(int pose) {
  ProjectUiState& ui = project_ui_;
  ui.selected_pose = pose;
  ui.basis_error.clear();
  const engine::BasisFrames frames = basisPose(pose);
  ui.edit_first = frames.first;
  ui.edit_last = frames.last;
  if (!document_ || frames.take.empty()) return;
  if (timeline_take_ == frames.take)
    clock_.seek(frames.first);
  else
    ui.takes.request(frames.take); // the panel previews the frame's markers
}

// [SECTION] Place markers

bool Studio::placeMarkers() {
  if (!document_ || project_ui_.placement.running()) return false;
  const Document& doc = *document_;
  if (doc.project.face_markers.size() < 3) {
    setError(doc.project.file.string() + ": place markers needs at least 3 face markers, the project has " +
             std::to_string(doc.project.face_markers.size()));
    return false;
  }
  project_ui_.placement_summary.clear();
  return project_ui_.placement.start(doc.project, doc.rig.neutral, doc.rig.paintable_faces);
}

} // namespace studio
