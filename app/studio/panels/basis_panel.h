#pragma once
// The sidebar's Basis section: the pose of each rig shape (and the neutral) with its take and frames, the editor of
// the selected pose (take, first and last frame, Use current frame, From rig), the preview of a frame the timeline
// does not play, "Suggest from take", and the diagnostics of the last solve's basis.
#include <filesystem>
#include <string>
#include <vector>

#include "document.h"
#include "panels/panel_widgets.h"
#include "panels/studio_actions.h"
#include "playback_clock.h"
#include "take_preview.h"

namespace studio {

// What the panel edits: the selected pose's frame fields and the suggestion's switches.
struct BasisPanelUi {
  const int& selected_pose; // kNeutralPose, a rig shape, or < kNeutralPose for none (actions.selectBasisPose sets it)
  int& edit_first;          // the editor's frame fields
  int& edit_last;
  const std::string& error; // the last basis edit's problem ("" if none)
  bool& suggest_all_takes;  // "Suggest from take" searches every take of the project
  bool& suggestion_window;  // the "Suggested basis" window is open
};

// The basis diagnostics of the last solve's set-up and the timeline take's head fit, as the panel lists them.
struct BasisDiagnosticsView {
  bool ready = false; // the basis is complete and solved
  const std::vector<std::string>& warnings;
  const std::vector<std::string>& layout_report;
  const std::string& head_fit_summary; // "" without head markers
  bool head_fit_over = false;          // some frames fit the head worse than the threshold
};

struct BasisPanelContext {
  const Document& document;
  const std::filesystem::path& timeline_take; // "" without takes
  const PlaybackClock& clock;
  TakePreview& takes; // reads the takes the preview shows
  BasisPanelUi ui;
  JobProgress suggestion_job = {};
  bool has_suggestion = false; // a suggestion landed (the window can be shown again)
  const std::string& suggestion_error;
  BasisDiagnosticsView diagnostics;
  bool solving = false;
  float ui_scale = 1.0f;
  StudioActions& actions;
};

void drawBasisPanel(BasisPanelContext& context);

} // namespace studio
