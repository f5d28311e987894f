#pragma once
// Studio: the application logic of mocapblend-studio, independent of the window. It owns the open Document, the
// playback clock, the background solve and the UI state; frameTick() runs one whole UI frame (upload to the
// renderer what changed by revision - RendererSync -, NewFrame, panels and input, Render), so tests can run N frames
// with a mock or a real renderer and an injected clock. The window (GLFW, ImGui backends) lives in the executable.
//
// Panels are free functions (panels/) over a context the studio hands them each frame; they trigger edits through
// StudioActions, which the studio implements. Input: the 3D viewport and the UV view are ImGui items (an image under
// an invisible button), so mouse input reaches them only when ImGui routes it there - the same gate as
// WantCaptureMouse for an app drawn behind the UI. The views hand it to the tools (tools/: camera, marker, paint);
// the paint tool turns it into engine::StrokeSamples; the engine paints.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "display_settings.h"
#include "document.h"
#include "engine/paint/brush.h"
#include "export_job.h"
#include "input_queue.h"
#include "orbit_camera.h"
#include "panels/studio_actions.h"
#include "panels/suggest_regions_panel.h"
#include "playback_clock.h"
#include "project_ui_state.h"
#include "region_palette_colour.h"
#include "render/renderer.h"
#include "renderer_sync.h"
#include "screen_rect.h"
#include "solve_job.h"
#include "studio_settings.h"
#include "tools/camera_tool.h"
#include "tools/marker_tool.h"
#include "tools/paint_tool.h"
#include "uv_view_camera.h"
#include "view_state.h"

namespace studio {

struct StudioOptions {
  bool popups = true; // modal dialogs (unsaved-changes guard, recovery offer); tests turn them off and answer
                      // through the API (resolveGuard, recoverMasks, discardRecovery)
  double autosave_seconds = 30.0; // unsaved mask edits are autosaved to a recovery file this long after them; <= 0 off
  bool keep_user_state = true;    // recent projects and recovery files in the config folder; off for --screenshot
  float ui_scale = 1.0f;          // HiDPI content scale: sizes in the layout are multiplied by it
};

// The panels (panels/) reach the studio through StudioActions: the public edits below that override it are what they
// can trigger.
class Studio : public StudioActions {
public:
  // @param[in] renderer  must outlive the studio
  explicit Studio(render::Renderer& renderer, StudioOptions options = {});
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // Opens a project (replacing the open one) and starts solving its first take. On failure the error (file and
  // problem) is shown in the UI and printed to stderr, and the open project stays open, unchanged.
  // @return true when it opened
  bool openProject(const std::filesystem::path& path);
  // Asks to open `path` at the start of the next frame (file drop, the Open dialog).
  void requestOpen(const std::filesystem::path& path) override { pending_open_ = path; }

  // One UI frame. Needs a current ImGui context with DisplaySize and the font atlas set (the window's backend, or a
  // test). Does not call ImGui's renderer backend: the caller draws ImGui::GetDrawData() afterwards.
  // @param[in] seconds  wall time since the previous frame (the playback clock advances by it), >= 0
  void frameTick(double seconds);

  // Saves to the project's own file / to `path` (masks first, then the project, atomically).
  bool save() override;
  bool saveAs(const std::filesystem::path& path) override;

  // [SECTION] Export (File > Export...): the current take, solved with the masks as painted, through the same
  // engine::writeTakeOutput() as `mocapblend retarget --out`. The extension picks the format (.glb, .gltf, .anim,
  // .json, .csv); it runs on a worker thread with a progress bar.
  // @return false (and shows why) without a solved take or while an export runs
  bool exportTake(const std::filesystem::path& out) override;
  bool exporting() const { return export_job_.running(); }
  // Waits for the running export (the next frameTick picks its result up). @return true if it finished in time
  bool waitForExport(double seconds) { return export_job_.wait(seconds); }
  // The last export's outcome for the status line ("" before the first).
  const std::string& exportMessage() const { return export_message_; }

  // [SECTION] State, for the window and for tests
  Document* document() { return document_.get(); }
  const std::string& error() const { return error_; } // the last open/save problem ("" if none)
  // What the open project opened with despite a problem (an unreadable mask file), shown until clicked away.
  const std::vector<std::string>& warnings() const { return warnings_; }
  PlaybackClock& clock() { return clock_; }
  OrbitCamera& camera() { return camera_; }
  engine::Brush& brush() { return brush_; }
  DisplaySettings& display() { return display_; }
  bool mirror() const { return mirror_; }
  // The settings remembered across launches (brush, mirror, playback speed and loop) as they are now; the studio
  // writes them to <config folder>/studio.json when they change (not with keep_user_state off).
  StudioSettings settings() const;
  void applySettings(const StudioSettings& settings);
  void setMirror(bool mirror) { mirror_ = mirror; }
  int takeIndex() const { return take_index_; }
  // The take on the timeline ("" without a project or takes); takeIndex() is its index in timelineTakes().
  const std::filesystem::path& timelineTake() const { return timeline_take_; }
  // Switches the take and starts its solve.
  void selectTake(int index) override;
  bool solving() const { return solve_job_.running(); }
  std::uint64_t solvesStarted() const { return solve_job_.started(); }
  bool hasSolve() const { return solve_.has_value() && solve_->status.ok(); }
  const std::optional<SolveResult>& solve() const { return solve_; }
  // Waits for the running solve (the next frameTick picks it up). @return true if it finished in time
  bool waitForSolve(double seconds) { return solve_job_.wait(seconds); }
  // #K by #S weights of the current frame, as last sent to the renderer (zeros before a solve).
  const Eigen::MatrixXf& frameWeights() const { return frame_weights_; }
  bool quitRequested() const { return quit_; }
  // The window's input events, fed to ImGui at the start of each frameTick (input_queue.h).
  InputQueue& input() { return input_; }
  // How long the main loop may wait for events before the next frame (glfwWaitEventsTimeout): 0 while something
  // plays, paints, is dragged, has input queued or settles after a change (a few frames); a short interval while a
  // background job runs (its progress bar moves; its end wakes the loop through wakeUi); the time left until the
  // autosave is due; else kIdleForever. @return seconds >= 0
  double idleSeconds() const;
  static constexpr double kIdleForever = 3600.0;
  // Asks to quit; with unsaved changes and popups on, asks first.
  void requestQuit() override;
  bool helpVisible() const { return show_help_; }

  // [SECTION] Project handling (studio_project.cpp)
  // The unsaved-changes guard: requestQuit() and requestOpen() with unsaved changes wait for an answer.
  GuardAction pendingGuard() const { return project_ui_.guard; }
  // The guard's question, naming the open project and, for an open, the project to open by their full paths
  // (both are often "project.json"). "" when no guard waits.
  std::string guardQuestion() const override;
  // Save (then go on, unless saving fails), Discard (drop the changes and their recovery file, go on) or Cancel.
  void resolveGuard(GuardChoice choice) override;
  // The Open and Save As file dialogs (also File menu, Ctrl+O, Ctrl+Shift+S).
  void showOpenDialog() override;
  void showSaveAsDialog() override;
  // File > Export...: the file browser in export mode, at "<take>.glb" beside the project (needs a solved take).
  void showExportDialog() override;
  FileBrowser& fileBrowser() { return project_ui_.browser; }
  // File > Open Recent, most recent first (kept in <config>/recent.json).
  const RecentProjects& recentProjects() const { return project_ui_.recent; }
  // Mask recovery: at open, a recovery file newer than the project is offered.
  bool recoveryOffered() const { return project_ui_.recovery_offered; }
  const std::filesystem::path& recoveryFile() const { return project_ui_.recovery_file; }
  // Replaces the masks with the recovered ones (one undo step; the document stays unsaved). @return false on error
  bool recoverMasks() override;
  // Deletes the recovery file and keeps the masks as saved.
  void discardRecovery() override;
  // Waits for a running autosave write. @return true when none runs
  bool waitForAutosave(double seconds);
  // Basis poses: kNeutralPose, or the index of a rig shape.
  static constexpr int kNeutralPose = engine::ProjectSession::kNeutralPose;
  // @return the pose's take and frames (an empty take if the project has none for it)
  engine::BasisFrames basisPose(int pose) const override;
  // Maps a pose to a take frame range, or a shape to the rig (BasisFrames::rig()) (one undo step; re-solves).
  // @param[in] label  the undo step's name ("" = "Basis <pose>")
  // @return false (error() says why) for a bad pose, first > last, a frame beyond the take's length when the take's
  //         length is known, or the neutral from the rig
  bool setBasisPose(int pose, const engine::BasisFrames& frames, const std::string& label = "") override;
  // Gives a rig shape its pose from the rig itself (the "From rig" button; one undo step).
  bool usePoseFromRig(int pose) override { return setBasisPose(pose, engine::BasisFrames::rig(), ""); }
  // Assigns the current timeline frame of the current take to the pose. @return false without a playing take
  bool useCurrentFrame(int pose) override;
  // Selects a pose in the Basis panel; if its take is the timeline's take the timeline seeks to its first frame,
  // otherwise the panel previews that frame's markers.
  void selectBasisPose(int pose) override;
  int selectedBasisPose() const { return project_ui_.selected_pose; }
  // What the Basis editor's "first" and "last" fields hold for the selected pose.
  std::pair<int, int> basisEditFrames() const { return {project_ui_.edit_first, project_ui_.edit_last}; }
  // True while the Basis panel reads a take for its preview and frame checks.
  bool readingBasisTake() const { return project_ui_.takes.loading(); }
  // [SECTION] Basis suggestions and diagnostics (studio_basis.cpp; panels/basis_panel.cpp)
  // "Suggest from take": engine::suggestBasisFromTakes on the timeline's take (or every take of the project) in the
  // background; the "Suggested basis" window lists the result. @return false (error() says why) if it cannot start
  bool suggestBasis(bool all_takes) override;
  bool suggestingBasis() const { return project_ui_.suggestion_job.running(); }
  // Waits for the search (the next frameTick shows it). @return true if it finished in time
  bool waitForSuggestion(double seconds) { return project_ui_.suggestion_job.wait(seconds); }
  // The last suggestion (nullopt before one, or after an error: suggestionError()).
  const std::optional<engine::TakeBasisSuggestion>& basisSuggestion() const { return project_ui_.suggestion; }
  const std::string& suggestionError() const { return project_ui_.suggestion_error; }
  // Row `row` of the suggestion: accepted when the project holds exactly its suggested pose (so undo un-accepts it).
  bool suggestionAccepted(int row) const override;
  bool suggestionRejected(int row) const override;
  // Accepts a row's best hold as the shape's pose (one undo step, "Accept suggested <shape>"). @return false for a
  // bad row or a row without a match
  bool acceptSuggestion(int row) override;
  // Rejects a row: "Accept all confident" skips it.
  void rejectSuggestion(int row) override;
  // Accepts every confident row not rejected nor accepted yet, as one undo step. @return how many it accepted
  int acceptConfidentSuggestions() override;
  // Moves the timeline to a row's hold (runner_up -1) or to one of its runner-ups, switching the timeline's take
  // when the hold is in another take (the seek happens once that take is read). @return false for a bad row
  bool jumpToSuggestion(int row, int runner_up = -1) override;
  // The basis diagnostics of the last solve's set-up (engine::setupWarnings and engine::observationReport),
  // recomputed with each solve, so after every basis or mask edit. Empty until the basis is complete and solved.
  bool basisDiagnosticsReady() const { return project_ui_.diagnostics_ready; }
  const std::vector<std::string>& basisWarnings() const { return project_ui_.basis_warnings; }
  const std::vector<std::string>& markerLayoutReport() const { return project_ui_.layout_report; }
  // The timeline take's head-marker RMS after alignment, per frame (mm, NaN: not aligned; engine::takeHeadFit),
  // and its statistics. Empty without head markers or before the take is read.
  const std::vector<float>& headFit() const;
  const engine::HeadFitStats& headFitStats() const { return project_ui_.head_fit; }

  // Starts "Place markers" in the background (the result is one undo step and re-solves). @return false if it
  // cannot start (no project, already running)
  bool placeMarkers() override;
  bool placingMarkers() const { return project_ui_.placement.running(); }
  // The last placement's result line in the Markers panel ("" before one).
  const std::string& placementSummary() const { return project_ui_.placement_summary; }
  // Waits for the placement (the next frameTick applies it). @return true if it finished in time
  bool waitForPlacement(double seconds) { return project_ui_.placement.wait(seconds); }

  // Where the views were drawn in the last frame.
  const ScreenRect& viewportRect() const { return viewport_rect_; }
  const ScreenRect& uvViewRect() const { return uv_camera_.rect; }
  // UV view mapping (u right, v up) <-> screen pixels of the last frame.
  glm::vec2 uvToScreen(const glm::vec2& uv) const;
  glm::vec2 screenToUv(const glm::vec2& screen) const;
  // Fits the unit UV square into the UV view.
  void fitUvView() override;

  // [SECTION] Views: 3D painting, cells, marker drag, residual heat, side by side (studio_views.cpp, studio_live.cpp)
  // The pane of the 3D view under a screen point: the whole view, or with side_by_side the left (0, global) or right
  // (1, localized) half. @return -1 outside the view
  int viewportPaneAt(const glm::vec2& screen) const;
  ScreenRect viewportPane(int pane) const;
  // The paintable-layout UV of the surface under a screen point of the 3D view (the surface as that pane shows it:
  // the current frame's blend). @return nullopt off the head or on a face that is not paintable
  std::optional<glm::vec2> viewportSurfaceUv(const glm::vec2& screen);
  // The cell under the mouse in the UV view in the last frame (cell view on): marker -1 when none.
  const CellHover& cellHover() const { return views_.cell_hover; }
  // The marker being dragged in the UV view (-1 when none).
  int draggedMarker() const { return marker_tool_.dragged(); }
  // |fit - target| per face marker for the current frame, mm (NaN: not seen); empty before a solve.
  const Eigen::VectorXf& markerResiduals() const { return views_.residuals; }
  // The same for the global solve shown in the side-by-side view's left pane (empty unless heat and side by side
  // are on and the global solve landed).
  const Eigen::VectorXf& compareMarkerResiduals() const { return views_.compare_residuals; }
  // The residual drawn at full heat (mm).
  float heatScale() const { return views_.heat_scale; }
  // The global solve of the take, for the side-by-side view (started when side_by_side is first shown).
  bool hasCompareSolve() const { return views_.compare.has_value() && views_.compare->status.ok(); }
  bool waitForCompareSolve(double seconds) { return views_.compare_job.wait(seconds); }
  // #K by #S: the global weights of the current frame as sent to the renderer's left pane.
  const Eigen::MatrixXf& compareFrameWeights() const { return views_.compare_weights; }
  // Single-frame re-solves done while painting (live feedback), and the last one's wall time in ms.
  int liveSolveCount() const { return views_.live_solves; }
  double liveSolveMs() const { return views_.live_ms; }

  // [SECTION] Region edits, each one undo step (the masks and the names together; engine::ProjectSession does them)
  // Appends an empty region named `name` (or "region N"). @return false if 16 regions exist or a stroke is open
  bool addRegion(const std::string& name = "") override;
  // Removes region `region`, giving its share to the others. @return false for the last region or a bad index
  bool removeRegion(int region) override;
  // Renames a region. @return false (and shows why) for an empty or duplicate name
  bool renameRegion(int region, const std::string& name) override;
  // What the Regions panel's rename field holds (the selected region's name unless the user is typing).
  std::string renameFieldText() const { return rename_buffer_; }

  // [SECTION] Suggested regions (studio_suggest.cpp; the window is panels/suggest_regions_panel.cpp)
  // Opens the "Suggest regions" window (the Regions panel's "Suggest regions..." button).
  void showSuggestRegions() override;
  bool suggestRegionsWindowOpen() const { return suggest_regions_.window; }
  // Starts engine::suggestMasks (K regions, sides, feather) at the document's mask resolution in the background,
  // with the per-region report on the document's markers; when it lands, the views preview it (regionSuggestion).
  // Opens the window. @return false (regionSuggestionError says why) without a project or while one runs; a bad K
  //         or feather fails in the job and is reported the same way
  bool suggestRegions(int regions, engine::SideSplit sides, double feather);
  bool suggestingRegions() const { return suggest_regions_.job.running(); }
  // Waits for the suggestion (the next frameTick shows it). @return true if it finished in time
  bool waitForRegionSuggestion(double seconds) { return suggest_regions_.job.wait(seconds); }
  // The suggestion the views show in place of the document's masks; null when none is previewed. The document
  // itself is unchanged until acceptRegionSuggestion().
  const MaskSuggestionResult* regionSuggestion() const;
  // Replaces the masks and region names with the previewed suggestion as one undo step ("Suggest K regions"), closes
  // the window and re-solves as after any region edit. @return false without a preview or while a stroke is open
  bool acceptRegionSuggestion();
  // Closes the window and ends the preview (a suggestion still running is dropped when it lands); nothing changes.
  void cancelRegionSuggestion();
  const std::string& regionSuggestionError() const { return suggest_regions_.error; }

private:
  // [SECTION] Frame steps (studio.cpp)
  void pollSolve();
  void pollExport();
  void startSolve(bool reuse_setup);
  void syncRenderer();
  // Renders the 3D viewport and the UV view into their textures (once a frame, after the last syncRenderer).
  void renderOffscreenViews();
  void updateFrameWeights();
  void handleShortcuts();
  // Presses of `key` this frame: the press itself plus the OS repeats of a held key (never ImGui's time-based
  // repeat, which fires during a short hold when frames are long).
  int keyPresses(int key) const;
  bool busy() const; // something plays, paints, is dragged or runs in the background
  void closeDocument();
  void setError(const std::string& text);
  void syncRegionUi();
  void saveSettingsIfChanged();
  // [SECTION] Project handling steps (studio_project.cpp)
  void handlePendingOpen();
  void tickProjectHandling(double seconds);
  void afterOpen();
  void afterSave(const std::filesystem::path& old_file);
  void stopProjectJobs();
  void tickAutosave(double seconds);
  void removeRecoveryFile();
  void rememberRecent(const std::filesystem::path& path);
  void pollSuggestion();
  void updateSolveReports(); // the basis diagnostics and the head fit of a solve that landed

  // [SECTION] Panels: the layout and each panel's context (studio_panels.cpp; the panels are in panels/)
  void drawUi();
  void drawSidebar(const ScreenRect& rect);
  void drawDialogs();
  // The actions only the panels take (StudioActions)
  void undo() override;
  void redo() override;
  void removeMissingRecent() override;
  // [SECTION] Suggested regions (studio_suggest.cpp)
  void pollRegionSuggestion();
  void stopRegionSuggestion(); // waits for a running suggestion and drops it (closing the document)
  void drawSuggestRegions();

  // [SECTION] Views; they hand their input to the tools (studio_views.cpp)
  void drawViewport(const ScreenRect& rect);
  void drawUvView(const ScreenRect& rect);
  void viewportInput();
  // Hands the pointer to the paint tool (a failure to open or paint is shown).
  void paintInput(const PaintPointer& pointer);
  MarkerToolSettings markerToolSettings() const;
  void drawUvOverlays(bool hovered, const glm::vec2& mouse);
  void prepareRayCast(int pane);
  // [SECTION] Live feedback and comparison (studio_live.cpp)
  void resetViewState();
  void pollCompareSolve();
  void liveResolve();
  void updateResiduals();
  void syncViewCaches();
  glm::vec3 heatColour(float residual_mm) const;

  std::vector<render::RegionStyle> regionStyles() const;
  std::vector<render::MarkerDot> markerDots() const;

  render::Renderer& renderer_;
  StudioOptions options_;
  std::unique_ptr<Document> document_;
  std::string error_;
  std::vector<std::string> warnings_;
  std::optional<std::filesystem::path> pending_open_;
  bool quit_ = false, show_help_ = false;
  InputQueue input_;
  std::filesystem::path settings_file_; // "" = settings not kept
  StudioSettings saved_settings_;
  int settle_frames_ = 0;     // frames still to draw after the last input or change (layouts, popups settle)
  ImVec2 last_display_{0, 0}; // a resize re-lays out
  ProjectUiState project_ui_; // studio_project.cpp

  // [SECTION] Playback and solve
  PlaybackClock clock_;
  std::filesystem::path clock_take_; // the take whose length the clock has (kept when a later solve of it fails)
  SolveJob solve_job_;
  ExportJob export_job_;
  std::string export_message_;
  std::optional<SolveResult> solve_;
  int take_index_ = 0;                  // into timelineTakes(document_->project)
  std::filesystem::path timeline_take_; // that take
  bool resolve_pending_ = false;        // the masks changed while a stroke was open or a solve ran
  std::uint64_t solved_mask_revision_ = 0;
  Eigen::MatrixXf frame_weights_;

  // [SECTION] Painting
  engine::Brush brush_;
  bool mirror_ = false;
  // The session revisions the studio last acted on: the mask weights (the live re-solve while painting) and the undo
  // steps (the take's re-solve). The renderer's caches keep their own (RendererSync).
  std::uint64_t seen_mask_weights_revision_ = 0, seen_steps_revision_ = 0;

  // [SECTION] Tools: what the views hand the pointer to (tools/)
  PaintTool paint_;
  MarkerTool marker_tool_;
  CameraTool camera_tool_;

  // [SECTION] Regions UI state (colours are presentation only; the project stores the masks)
  std::uint64_t styles_revision_ = 0; // bumped when the colours, visibility or solo below change
  std::vector<glm::vec3> region_colours_;
  std::vector<bool> region_visible_;
  int solo_region_ = -1;
  int rename_region_ = -1;
  char rename_buffer_[128] = {};
  bool rename_typing_ = false;       // the rename field had the keyboard in the last frame
  SuggestRegionsUi suggest_regions_; // "Suggest regions...": its window, job and previewed suggestion

  // [SECTION] Views
  OrbitCamera camera_;
  ScreenRect viewport_rect_;
  UvViewCamera uv_camera_;
  DisplaySettings display_;
  std::uintptr_t viewport_texture_ = 0, uv_texture_ = 0;
  ViewState views_; // studio_views.cpp, studio_live.cpp

  // [SECTION] Renderer sync: what the renderer's caches were last uploaded from (renderer_sync.h)
  RendererSync renderer_sync_;
  std::uint64_t document_generation_ = 0; // bumped at each open: a new rig
  std::uint64_t solve_revision_ = 0;      // bumped when a take solve lands or is dropped
};

} // namespace studio
