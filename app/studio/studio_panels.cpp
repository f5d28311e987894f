// Studio panels: the fixed layout (sidebar left, 3D view, UV view right, timeline along the bottom) and, for each
// panel, its context for the frame: what it reads, the UI state it edits and the studio as its StudioActions. The
// panels themselves are free functions in panels/; the views are in studio_views.cpp.
//
// [SECTION] Layout
// [SECTION] Sidebar
// [SECTION] Windows and dialogs
// [SECTION] Actions the panels take
#include <algorithm>
#include <imgui.h>

#include "panels/basis_panel.h"
#include "panels/brush_panel.h"
#include "panels/display_panel.h"
#include "panels/help_panel.h"
#include "panels/markers_panel.h"
#include "panels/menu_bar_panel.h"
#include "panels/project_dialogs.h"
#include "panels/project_panel.h"
#include "panels/regions_panel.h"
#include "panels/suggested_basis_window.h"
#include "panels/timeline_panel.h"
#include "studio.h"

namespace studio {

// [SECTION] Layout

void Studio::drawUi() {
  const ImGuiIO& io = ImGui::GetIO();
  const float s = options_.ui_scale;
  MenuBarPanelContext menu{.document = document_.get(),
                           .stroke_open = paint_.stroking(),
                           .recent = project_ui_.recent,
                           .can_export = hasSolve() && !export_job_.running(),
                           .display = display_,
                           .show_help = show_help_,
                           .ui_scale = s,
                           .actions = *this};
  drawMenuBarPanel(menu);
  syncRegionUi(); // the menu's undo/redo may have added or removed a region
  const float top = ImGui::GetFrameHeight();
  const float W = io.DisplaySize.x, H = io.DisplaySize.y;
  // Fixed fractions, clamped to usable sizes: sidebar left, UV view right, timeline along the bottom.
  const float left = std::clamp(W * 0.19f, 220.0f * s, 340.0f * s);
  const float right = std::clamp(W * 0.33f, 240.0f * s, W * 0.45f);
  const float bottom = std::clamp(H * 0.22f, 150.0f * s, 280.0f * s);
  const float mid_bottom = std::max(top + 50.0f, H - bottom);
  drawSidebar({{0.0f, top}, {left, H}});
  drawViewport({{left, top}, {std::max(left + 50.0f, W - right), mid_bottom}});
  drawUvView({{std::max(left + 50.0f, W - right), top}, {W, mid_bottom}});
  const engine::HeadFitStats& head_fit = project_ui_.head_fit;
  TimelinePanelContext timeline{.rect = {{left, mid_bottom}, {W, H}},
                                .document = document_.get(),
                                .take_index = take_index_,
                                .take = timeline_take_,
                                .clock = clock_,
                                .solve = solve_,
                                .solve_job = {solve_job_.running(), solve_job_.progress()},
                                .export_job = {export_job_.running(), export_job_.progress()},
                                .export_message = export_message_,
                                .brush_region = brush_.region,
                                .head_fit = {headFit(), head_fit, project_ui_.head_fit_summary},
                                .ui_scale = s,
                                .actions = *this};
  drawTimelinePanel(timeline);
  if (show_help_) {
    HelpPanelContext help{.open = show_help_};
    drawHelpPanel(help);
  }
  drawDialogs();
}

// [SECTION] Sidebar

void Studio::drawSidebar(const ScreenRect& rect) {
  placeWindow(rect);
  ImGui::Begin("Tools", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "MOCAPBLEND STUDIO");
  ImGui::Separator();
  if (!document_) {
    ImGui::TextWrapped("No project open. Use File > Open, drop a project.json on the window, or pass it on the "
                       "command line.");
    ImGui::End();
    return;
  }
  const Document& doc = *document_;
  ProjectUiState& ui = project_ui_;
  const float s = options_.ui_scale;
  if (ImGui::CollapsingHeader("Project", ImGuiTreeNodeFlags_DefaultOpen)) {
    ProjectPanelContext project{.document = doc, .actions = *this};
    drawProjectPanel(project);
  }
  if (ImGui::CollapsingHeader("Regions", ImGuiTreeNodeFlags_DefaultOpen)) {
    syncRegionUi();
    RegionsPanelContext regions{.document = doc,
                                .ui = {.colours = region_colours_,
                                       .visible = region_visible_,
                                       .solo = solo_region_,
                                       .looks_revision = styles_revision_,
                                       .selected = brush_.region,
                                       .rename_region = rename_region_,
                                       .rename_buffer = rename_buffer_,
                                       .rename_capacity = static_cast<int>(sizeof rename_buffer_),
                                       .rename_typing = rename_typing_},
                                .actions = *this};
    drawRegionsPanel(regions);
  }
  if (ui.open_basis_panel) ImGui::SetNextItemOpen(true);
  ui.open_basis_panel = false;
  if (ImGui::CollapsingHeader("Basis")) {
    BasisPanelContext basis{.document = doc,
                            .timeline_take = timeline_take_,
                            .clock = clock_,
                            .takes = ui.takes,
                            .ui = {.selected_pose = ui.selected_pose,
                                   .edit_first = ui.edit_first,
                                   .edit_last = ui.edit_last,
                                   .error = ui.basis_error,
                                   .suggest_all_takes = ui.suggest_all_takes,
                                   .suggestion_window = ui.suggestion_window},
                            .suggestion_job = {ui.suggestion_job.running(), ui.suggestion_job.progress()},
                            .has_suggestion = ui.suggestion.has_value(),
                            .suggestion_error = ui.suggestion_error,
                            .diagnostics = {.ready = ui.diagnostics_ready,
                                            .warnings = ui.basis_warnings,
                                            .layout_report = ui.layout_report,
                                            .head_fit_summary = ui.head_fit_summary,
                                            .head_fit_over = ui.head_fit.over_frames > 0},
                            .solving = solve_job_.running(),
                            .ui_scale = s,
                            .actions = *this};
    drawBasisPanel(basis);
  }
  if (ImGui::CollapsingHeader("Markers")) {
    MarkersPanelContext markers{.document = doc,
                                .placement = {ui.placement.running(), ui.placement.progress()},
                                .placement_summary = ui.placement_summary,
                                .actions = *this};
    drawMarkersPanel(markers);
  }
  if (ImGui::CollapsingHeader("Brush", ImGuiTreeNodeFlags_DefaultOpen)) {
    BrushPanelContext brush{.brush = brush_, .mirror = mirror_, .undo = &doc.undo};
    drawBrushPanel(brush);
  }
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    DisplayPanelContext display{.display = display_, .ui_scale = s};
    drawDisplayPanel(display);
  }
  ImGui::End();
}

// [SECTION] Windows and dialogs

void Studio::drawDialogs() {
  ProjectUiState& ui = project_ui_;
  ProjectDialogsContext dialogs{.browser = ui.browser,
                                .popups = options_.popups,
                                .guard = ui.guard,
                                .guard_popup = ui.guard_popup,
                                .recovery_offered = ui.recovery_offered,
                                .recovery_popup = ui.recovery_popup,
                                .recovery_file = ui.recovery_file,
                                .ui_scale = options_.ui_scale,
                                .actions = *this};
  drawProjectDialogs(dialogs);
  if (document_ && ui.suggestion && ui.suggestion_window) {
    SuggestedBasisWindowContext window{
        .suggestion = *ui.suggestion, .open = ui.suggestion_window, .ui_scale = options_.ui_scale, .actions = *this};
    drawSuggestedBasisWindow(window);
  }
  drawSuggestRegions();
}

// [SECTION] Actions the panels take

void Studio::undo() {
  if (document_ && !paint_.stroking()) document_->undo.undo();
}

void Studio::redo() {
  if (document_ && !paint_.stroking()) document_->undo.redo();
}

void Studio::removeMissingRecent() {
  ProjectUiState& ui = project_ui_;
  ui.recent.pruneMissing();
  if (const engine::Status s = ui.recent.save(); !s) setError("could not update the recent projects list: " + s.text());
}

} // namespace studio
