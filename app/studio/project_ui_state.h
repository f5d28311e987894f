#pragma once
// ProjectUiState: the studio's project-handling state (studio_project.cpp): the file dialog, recent projects, the
// unsaved-changes guard, mask autosave and recovery, the Basis panel and the Place markers job. Kept in one member
// of Studio so that studio.h stays small.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "basis_suggestion_job.h"
#include "engine/solve/head_fit.h"
#include "file_browser.h"
#include "marker_placement_job.h"
#include "mask_autosave.h"
#include "recent_projects.h"
#include "take_preview.h"
#include "unsaved_changes_guard.h"

namespace studio {

struct ProjectUiState {
  FileBrowser browser;
  RecentProjects recent;
  std::filesystem::path config_dir; // configDirectory(), read once; empty = no recent list, no recovery
  bool config_loaded = false;
  // Reads the config folder and the recent list, once. @return ok, or a problem to show
  engine::Status loadConfig();

  // [SECTION] Unsaved-changes guard
  GuardAction guard = GuardAction::kNone;
  std::filesystem::path guard_open; // the project to open after kOpen is answered
  bool guard_popup = false;         // open the modal at the next frame
  bool open_unguarded = false;      // the guard was answered: the pending open goes ahead

  // [SECTION] Autosave and recovery
  MaskAutosave autosave;
  std::filesystem::path recovery_file; // of the open project
  bool recovery_offered = false;       // a recovery file newer than the project was found at open
  bool recovery_popup = false;
  bool recovery_written = false;        // this session wrote recovery_file
  double dirty_seconds = 0.0;           // unsaved, not yet autosaved time
  std::uint64_t autosaved_revision = 0; // undo revision of the last autosave (0 = none)

  // [SECTION] Basis panel
  int selected_pose = -2; // -1 the neutral, 0.. rig shapes, -2 none
  int edit_first = 0, edit_last = 0, edit_take = 0;
  std::string basis_error;       // shown in the panel
  bool open_basis_panel = false; // open the panel's header at the next frame (shapes without a pose at open)
  TakePreview takes;

  // [SECTION] Suggest from take (the "Suggested basis" window)
  BasisSuggestionJob suggestion_job;
  bool suggest_all_takes = false; // search every take of the project, not only the timeline's
  std::optional<engine::TakeBasisSuggestion> suggestion;
  std::vector<bool> suggestion_rejected; // per suggestion.shapes row (accepted = the project has the suggested pose)
  std::string suggestion_error;
  bool suggestion_window = false;
  // A jump to a take the timeline does not play yet: seek there when that take's solve (or read) lands.
  std::filesystem::path jump_take;
  int jump_frame = -1;

  // [SECTION] Basis diagnostics (of the last solve's set-up) and the head fit (of the timeline's take)
  bool diagnostics_ready = false;
  std::vector<std::string> basis_warnings; // engine::setupWarnings
  std::vector<std::string> layout_report;  // engine::observationReport
  engine::HeadFitStats head_fit;           // of the last solve's head_rms
  std::string head_fit_summary;            // engine::headFitSummary, "" without head markers

  // [SECTION] Rebuilding after project edits
  std::uint64_t seen_project_revision = 0;
  bool setup_stale = false; // the next solve must rebuild the retarget setup (the basis changed)

  // [SECTION] Place markers
  MarkerPlacementJob placement;
  std::string placement_summary; // the last placement's result, for the Markers panel
};

} // namespace studio
