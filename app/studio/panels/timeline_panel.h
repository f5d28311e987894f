#pragma once
// The timeline along the bottom: the take picker, the transport (first, step, play, step, last, loop, speed), the
// frame and the solve's and export's status, the scrub bar with the brush region's busiest weight curves behind it,
// and the head-marker fit strip under it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "document.h"
#include "engine/solve/head_fit.h"
#include "panels/panel_widgets.h"
#include "panels/studio_actions.h"
#include "playback_clock.h"
#include "screen_rect.h"
#include "solve_job.h"

namespace studio {

// The timeline take's head-marker fit, as the strip draws it.
struct HeadFitView {
  const std::vector<float>& rms; // #frames head-marker RMS after alignment (mm, NaN: not aligned); empty without one
  const engine::HeadFitStats& stats;
  const std::string& summary; // engine::headFitSummary
};

struct TimelinePanelContext {
  ScreenRect rect;                    // where the layout puts the timeline
  const Document* document = nullptr; // the open project, null without one
  int take_index = 0;                 // the timeline's take, into timelineTakes(document->project)
  const std::filesystem::path& take;  // that take ("" without takes)
  PlaybackClock& clock;
  const std::optional<SolveResult>& solve; // the take's last solve
  JobProgress solve_job = {};
  JobProgress export_job = {};
  const std::string& export_message; // the last export's outcome ("" before one)
  int brush_region = 0;              // the region whose weight curves are drawn
  HeadFitView head_fit;
  float ui_scale = 1.0f;
  StudioActions& actions;
};

void drawTimelinePanel(TimelinePanelContext& context);

} // namespace studio
