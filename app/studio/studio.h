#pragma once
// Studio: the application logic of mocapblend-studio, independent of the window. It owns the open Document, the
// playback clock, the background solve and the UI state; frameTick() runs one whole UI frame (sync the renderer's
// caches from dirty flags, NewFrame, panels and input, Render), so tests can run N frames with a mock or a real
// renderer and an injected clock. The window (GLFW, ImGui backends) lives in the executable.
//
// Input: the 3D viewport and the UV view are ImGui items (an image under an invisible button), so mouse input reaches
// them only when ImGui routes it there - the same gate as WantCaptureMouse for an app drawn behind the UI. The app
// turns that input into engine::StrokeSamples; the engine paints.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "document.h"
#include "engine/brush.h"
#include "engine/stroke_undo_scope.h"
#include "orbit_camera.h"
#include "playback_clock.h"
#include "render/renderer.h"
#include "solve_job.h"

namespace studio {

struct StudioOptions {
  bool popups = true;    // modal dialogs (quit guard, open); tests turn them off
  float ui_scale = 1.0f; // HiDPI content scale: sizes in the layout are multiplied by it
};

// What the views show (the Display panel).
struct DisplaySettings {
  float mask_opacity = 0.65f; // [0, 1] region-colour overlay
  bool wireframe = false;     // triangle edges in the 3D view
  bool show_markers = true;   // marker dots in both views
  bool uv_wireframe = true;   // UV layout edges in the UV view
};

// A screen rectangle in ImGui pixels (origin top-left).
struct ScreenRect {
  glm::vec2 min{0.0f}, max{0.0f};
  glm::vec2 size() const { return max - min; }
  bool valid() const { return max.x > min.x && max.y > min.y; }
};

class Studio {
public:
  // @param[in] renderer  must outlive the studio
  explicit Studio(render::Renderer& renderer, StudioOptions options = {});
  ~Studio();
  Studio(const Studio&) = delete;
  Studio& operator=(const Studio&) = delete;

  // Opens a project (replacing the open one) and starts solving its first take. On failure the error (file and
  // problem) is shown in the UI and printed to stderr, and the previous document stays closed.
  // @return true when it opened
  bool openProject(const std::filesystem::path& path);
  // Asks to open `path` at the start of the next frame (file drop, the Open dialog).
  void requestOpen(const std::filesystem::path& path) { pending_open_ = path; }

  // One UI frame. Needs a current ImGui context with DisplaySize and the font atlas set (the window's backend, or a
  // test). Does not call ImGui's renderer backend: the caller draws ImGui::GetDrawData() afterwards.
  // @param[in] seconds  wall time since the previous frame (the playback clock advances by it), >= 0
  void frameTick(double seconds);

  // Saves to the project's own file / to `path` (masks first, then the project, atomically).
  bool save();
  bool saveAs(const std::filesystem::path& path);

  // [SECTION] State, for the window and for tests
  Document* document() { return document_.get(); }
  const std::string& error() const { return error_; } // the last open/save problem ("" if none)
  PlaybackClock& clock() { return clock_; }
  OrbitCamera& camera() { return camera_; }
  engine::Brush& brush() { return brush_; }
  DisplaySettings& display() { return display_; }
  bool mirror() const { return mirror_; }
  void setMirror(bool mirror) { mirror_ = mirror; }
  int takeIndex() const { return take_index_; }
  // Switches the take and starts its solve.
  void selectTake(int index);
  bool solving() const { return solve_job_.running(); }
  bool hasSolve() const { return solve_.has_value() && solve_->status.ok(); }
  const std::optional<SolveResult>& solve() const { return solve_; }
  // Waits for the running solve (the next frameTick picks it up). @return true if it finished in time
  bool waitForSolve(double seconds) { return solve_job_.wait(seconds); }
  // #K by #S weights of the current frame, as last sent to the renderer (zeros before a solve).
  const Eigen::MatrixXf& frameWeights() const { return frame_weights_; }
  bool quitRequested() const { return quit_; }
  // Asks to quit; with unsaved changes and popups on, asks first.
  void requestQuit();
  bool helpVisible() const { return show_help_; }

  // Where the views were drawn in the last frame.
  const ScreenRect& viewportRect() const { return viewport_rect_; }
  const ScreenRect& uvViewRect() const { return uv_rect_; }
  // UV view mapping (u right, v up) <-> screen pixels of the last frame.
  glm::vec2 uvToScreen(const glm::vec2& uv) const;
  glm::vec2 screenToUv(const glm::vec2& screen) const;
  // Fits the unit UV square into the UV view.
  void fitUvView();

  // [SECTION] Region edits, each one undo step (the masks and the names together)
  // Appends an empty region named `name` (or "region N"). @return false if 16 regions exist or a stroke is open
  bool addRegion(const std::string& name = "");
  // Removes region `region`, giving its share to the others. @return false for the last region or a bad index
  bool removeRegion(int region);
  // Renames a region. @return false (and shows why) for an empty or duplicate name
  bool renameRegion(int region, const std::string& name);

private:
  // [SECTION] Frame steps (studio.cpp)
  void pollSolve();
  void startSolve(bool reuse_setup);
  void syncRenderer();
  void updateFrameWeights();
  void handleShortcuts();
  void closeDocument();
  void setError(const std::string& text);
  void syncRegionUi();

  // [SECTION] Panels (studio_panels.cpp)
  void drawUi();
  void drawMenuBar();
  void drawSidebar(const ScreenRect& rect);
  void drawRegions();
  void drawBrush();
  void drawTimeline(const ScreenRect& rect);
  void drawWeightCurves(const glm::vec2& size);
  void drawHelp();
  void drawDialogs();

  // [SECTION] Views and their input (studio_views.cpp)
  void drawViewport(const ScreenRect& rect);
  void drawUvView(const ScreenRect& rect);
  void paintInput(bool active, const glm::vec2& mouse);
  void endStroke(bool cancel);

  std::vector<render::RegionStyle> regionStyles() const;
  std::vector<render::MarkerDot> markerDots() const;

  render::Renderer& renderer_;
  StudioOptions options_;
  std::unique_ptr<Document> document_;
  std::string error_;
  std::optional<std::filesystem::path> pending_open_;
  bool quit_ = false, confirm_quit_ = false, show_help_ = false, show_open_ = false;
  char open_path_[1024] = {};

  // [SECTION] Playback and solve
  PlaybackClock clock_;
  SolveJob solve_job_;
  std::optional<SolveResult> solve_;
  int take_index_ = 0;
  bool resolve_pending_ = false; // the masks changed while a stroke was open or a solve ran
  std::uint64_t solved_mask_revision_ = 0;
  Eigen::MatrixXf frame_weights_;

  // [SECTION] Painting
  engine::Brush brush_;
  bool mirror_ = false;
  std::optional<engine::StrokeUndoScope> stroke_;
  double stroke_time_ = 0.0;
  std::uint64_t seen_paint_revision_ = 0, seen_undo_revision_ = 0;

  // [SECTION] Regions UI state (colours are presentation only; the project stores the masks)
  std::vector<glm::vec3> region_colours_;
  std::vector<bool> region_visible_;
  int solo_region_ = -1;
  int rename_region_ = -1;
  char rename_buffer_[128] = {};
  int selected_marker_ = -1;

  // [SECTION] Views
  OrbitCamera camera_;
  ScreenRect viewport_rect_, uv_rect_;
  glm::vec2 uv_centre_{0.5f, 0.5f};
  float uv_zoom_ = 0.0f; // pixels per UV unit; 0 = fit at the next frame
  DisplaySettings display_;
  std::uintptr_t viewport_texture_ = 0, uv_texture_ = 0;

  // [SECTION] Renderer sync (dirty flags)
  bool rig_uploaded_ = false, styles_dirty_ = true, markers_dirty_ = true, frame_weights_dirty_ = true;
  std::uint64_t uploaded_mask_weights_revision_ = 0;
  engine::TexelRect mask_dirty_;
  bool mask_realloc_ = true;
  int uploaded_mask_regions_ = -1;
  int uploaded_frame_ = -1;
};

// Colour of region `index` in the default palette (distinct, readable on dark grey).
glm::vec3 regionPaletteColour(int index);

} // namespace studio
