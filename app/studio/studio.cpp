#include "studio.h"

#include "config_directory.h"

#include <GLFW/glfw3.h> // key codes only: the GLFW backend fills io.KeysDown[] with them
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>

namespace studio {

Studio::Studio(render::Renderer& renderer, StudioOptions options) : renderer_(renderer), options_(options) {
  // The brush, mirror and playback settings of the last session (or the defaults).
  StudioSettings settings;
  if (options_.keep_user_state) {
    if (const std::filesystem::path dir = configDirectory(); !dir.empty()) settings_file_ = dir / "studio.json";
    if (const engine::Status status = loadStudioSettings(settings_file_, settings); !status)
      setError("the remembered studio settings are ignored: " + status.text());
  }
  applySettings(settings);
  saved_settings_ = settings;
}

StudioSettings Studio::settings() const {
  StudioSettings s;
  s.brush_mode = brush_.mode;
  s.brush_radius = brush_.radius;
  s.brush_strength = brush_.strength;
  s.brush_hardness = brush_.hardness;
  s.fill_tolerance = brush_.fill_tolerance;
  s.mirror = mirror_;
  s.playback_speed = clock_.speed;
  s.loop = clock_.loop;
  return s;
}

void Studio::applySettings(const StudioSettings& s) {
  brush_.mode = s.brush_mode;
  brush_.radius = s.brush_radius;
  brush_.strength = s.brush_strength;
  brush_.hardness = s.brush_hardness;
  brush_.fill_tolerance = s.fill_tolerance;
  mirror_ = s.mirror;
  clock_.speed = s.playback_speed;
  clock_.loop = s.loop;
}

void Studio::saveSettingsIfChanged() {
  // Once a slider is let go, not at every step of a drag.
  if (settings_file_.empty() || ImGui::IsAnyItemActive()) return;
  const StudioSettings now = settings();
  if (now == saved_settings_) return;
  saved_settings_ = now; // a failed write is reported once, not every frame
  if (const engine::Status status = saveStudioSettings(settings_file_, now); !status)
    setError("could not remember the studio settings: " + status.text());
}

Studio::~Studio() {
  paint_.cancel();
  solve_job_.cancel();
}

void Studio::setError(const std::string& text) {
  error_ = text;
  if (!text.empty()) std::fprintf(stderr, "mocapblend-studio: error: %s\n", text.c_str());
}

void Studio::closeDocument() {
  paint_.cancel();
  solve_job_.cancel();
  stopProjectJobs();
  stopRegionSuggestion();
  resetViewState();
  solve_.reset();
  document_.reset();
  warnings_.clear();
  updateSolveReports(); // nothing to report without a document
  frame_weights_.resize(0, 0);
}

bool Studio::openProject(const std::filesystem::path& path) {
  // Read the new project before closing the open one: a project that does not open leaves the current one as it was.
  std::unique_ptr<Document> document;
  const engine::Status status = engine::openProjectSession(path, document);
  if (!status) {
    setError(status.text());
    return false;
  }
  closeDocument();
  error_.clear();
  document_ = std::move(document);
  // Unreadable mask files do not block the project: say which, in the UI and on stderr.
  warnings_ = document_->mask_warnings;
  for (const std::string& warning : warnings_)
    std::fprintf(stderr, "mocapblend-studio: warning: %s\n", warning.c_str());
  const int regions = document_->regionCount();
  region_colours_.clear();
  region_visible_.assign(static_cast<size_t>(regions), true);
  for (int k = 0; k < regions; ++k)
    region_colours_.push_back(regionPaletteColour(k));
  solo_region_ = -1;
  brush_.region = 0;
  camera_ = OrbitCamera{};
  camera_.frame(glm::vec3(document_->bounds_min.x(), document_->bounds_min.y(), document_->bounds_min.z()),
                glm::vec3(document_->bounds_max.x(), document_->bounds_max.y(), document_->bounds_max.z()));
  uv_camera_.zoom = 0.0f;
  ++document_generation_; // the renderer's caches start over (RendererSync::rig)
  // What the open computed is taken as seen: the first frame uploads it all, and the open solves once, below.
  seen_mask_weights_revision_ = document_->revisions().mask_weights;
  seen_steps_revision_ = document_->revisions().steps;
  frame_weights_.setZero(regions, document_->rig.shapeCount());
  take_index_ = 0;
  const double speed = clock_.speed;
  const bool loop = clock_.loop;
  clock_ = PlaybackClock{};
  clock_.speed = speed; // the playback settings are the user's, not the project's
  clock_.loop = loop;
  clock_take_.clear();
  timeline_take_ =
      timelineTakes(document_->project).empty() ? std::filesystem::path() : timelineTakes(document_->project).front();
  if (!timeline_take_.empty()) startSolve(false);
  afterOpen();
  return true;
}

void Studio::selectTake(int index) {
  const std::vector<std::filesystem::path> takes =
      document_ ? timelineTakes(document_->project) : std::vector<std::filesystem::path>{};
  if (index < 0 || index >= static_cast<int>(takes.size())) return;
  take_index_ = index;
  timeline_take_ = takes[index];
  solve_.reset();
  ++solve_revision_;
  startSolve(true);
}

void Studio::startSolve(bool reuse_setup) {
  if (!document_ || timeline_take_.empty()) return;
  // A basis edit invalidates the setup (the basis matrix S), not just the marker weights.
  solve_job_.start(projectForSolve(*document_), take_index_, document_->marker_weights, document_->masks.region_names,
                   document_->solved_shapes, document_->mask_weights_revision, reuse_setup && !project_ui_.setup_stale);
  project_ui_.setup_stale = false;
  resolve_pending_ = false;
}

bool Studio::exportTake(const std::filesystem::path& out) {
  if (!document_ || !hasSolve() || !solve_->setup) {
    setError(out.string() + ": nothing to export yet: open a project and wait for its take to be solved");
    return false;
  }
  if (export_job_.running()) {
    setError(out.string() + ": an export is already running");
    return false;
  }
  // The formats that carry the mesh get r_k(v) of the masks as painted, like the view.
  engine::RegionRig rig;
  rig.rig = document_->rig;
  if (solve_->setup->mode == engine::SolveMode::global) {
    rig.region_names = {"global"};
    rig.region_weights = Eigen::MatrixXf::Ones(document_->rig.vertexCount(), 1);
  } else {
    rig.region_names = document_->masks.region_names;
    rig.region_weights = document_->vertex_weights;
  }
  export_message_ = "exporting " + out.filename().string() + "...";
  return export_job_.start(projectForSolve(*document_), solve_->setup, std::move(rig), solve_->take_file, out);
}

void Studio::pollExport() {
  ExportResult result;
  if (!export_job_.takeResult(result)) return;
  if (!result.status) {
    export_message_ = "export failed";
    setError(result.status.text());
    return;
  }
  export_message_ = "exported " + result.out.filename().string() + " (" + std::to_string(result.summary.frames) +
                    " frames" + (result.report.empty() ? "" : "; " + result.report) + ")";
}

void Studio::pollSolve() {
  SolveResult result;
  if (!solve_job_.takeResult(result)) return;
  // The take's length reaches the clock also when the take could be read but not solved (shapes without a pose:
  // the timeline is where their frames are picked).
  if (result.frame_count > 0 && (clock_take_ != result.take_file || clock_.frameCount() != result.frame_count)) {
    clock_.setTake(result.rate, result.frame_count);
    clock_take_ = result.take_file;
  }
  ProjectUiState& ui = project_ui_;
  if (ui.jump_frame >= 0 && result.frame_count > 0 && ui.jump_take == result.take_file) {
    clock_.seek(ui.jump_frame); // a jump to a suggested hold in this take
    ui.jump_frame = -1;
  }
  // Missing poses are not an error of the solve: the Basis panel and the timeline say what is missing.
  if (!result.status && result.shapes_without_pose.empty()) setError(result.status.text());
  if (result.status) solved_mask_revision_ = result.mask_revision;
  solve_ = std::move(result);
  ++solve_revision_;
  updateSolveReports();
}

void Studio::updateFrameWeights() {
  if (!document_) return;
  const int regions = document_->regionCount(), shapes = document_->rig.shapeCount();
  frame_weights_.setZero(regions, shapes);
  if (!hasSolve() || solve_->shape_count != shapes || solve_->frame_count == 0) return;
  const int frame = std::clamp(clock_.frame(), 0, solve_->frame_count - 1);
  for (int k = 0; k < regions; ++k) {
    // Global mode solves one region: every mask region gets its weights.
    const int solved = std::min(k, solve_->region_count - 1);
    for (int i = 0; i < shapes; ++i)
      frame_weights_(k, i) = solve_->weights(solved * shapes + i, frame);
  }
  // While painting, the current frame shows its live re-solve until a take solve with those masks lands.
  if (views_.live_frame == frame && views_.live_mask_revision > solved_mask_revision_ &&
      views_.live_weights_frame.rows() == regions && views_.live_weights_frame.cols() == shapes)
    frame_weights_ = views_.live_weights_frame;
}

void Studio::syncRegionUi() {
  // Regions come and go with edits and their undo: keep the colours of the ones that stay, colour the new ones.
  const int regions = document_ ? document_->regionCount() : 0;
  if (static_cast<int>(region_colours_.size()) == regions) return;
  while (static_cast<int>(region_colours_.size()) < regions)
    region_colours_.push_back(regionPaletteColour(static_cast<int>(region_colours_.size())));
  region_colours_.resize(static_cast<size_t>(regions));
  region_visible_.resize(static_cast<size_t>(regions), true);
  if (solo_region_ >= regions) solo_region_ = -1;
  brush_.region = std::clamp(brush_.region, 0, std::max(regions - 1, 0));
  rename_region_ = -1;
  ++styles_revision_;
}

bool Studio::addRegion(const std::string& name) {
  if (!document_) return false;
  Document& doc = *document_;
  if (const engine::Status s = doc.addRegion(name); !s) {
    setError(s.text());
    return false;
  }
  syncRegionUi();
  brush_.region = doc.regionCount() - 1;
  return true;
}

bool Studio::removeRegion(int region) {
  if (!document_) return false;
  Document& doc = *document_;
  if (const engine::Status s = doc.removeRegion(region); !s) {
    setError(s.text());
    return false;
  }
  region_colours_.erase(region_colours_.begin() + region);
  region_visible_.erase(region_visible_.begin() + region);
  // The colours already match the new count, so syncRegionUi would keep the indices: move them past the removed
  // region here (the brush paints the same region as before, or the one that took the removed one's place).
  if (brush_.region > region) --brush_.region;
  brush_.region = std::clamp(brush_.region, 0, doc.regionCount() - 1);
  if (solo_region_ == region)
    solo_region_ = -1;
  else if (solo_region_ > region)
    --solo_region_;
  rename_region_ = -1; // the rename field shows the selected region's name again
  syncRegionUi();
  ++styles_revision_;
  return true;
}

bool Studio::renameRegion(int region, const std::string& name) {
  if (!document_) return false;
  if (const engine::Status s = document_->renameRegion(region, name); !s) {
    setError(s.message);
    return false;
  }
  return true;
}

void Studio::syncRenderer() {
  if (!document_) return;
  syncRegionUi();
  Document& doc = *document_;
  RendererSync& sync = renderer_sync_;
  if (const engine::Status s = sync.rig(renderer_, doc, document_generation_); !s)
    setError(doc.project.file.string() + ": " + s.message);
  // The masks changed (paint, undo, redo, a region edit): the session refreshed the weights; RendererSync uploads the
  // texels it changed since the last upload.
  const engine::SessionRevisions& revisions = doc.revisions();
  if (revisions.mask_weights != seen_mask_weights_revision_) {
    seen_mask_weights_revision_ = revisions.mask_weights;
    views_.residuals_dirty = true;
    if (paint_.stroking()) liveResolve(); // the current frame, at once
  }
  // The whole take after a finished step (a stroke's end, an edit, undo, redo), not during a stroke.
  if (revisions.steps != seen_steps_revision_) {
    seen_steps_revision_ = revisions.steps;
    resolve_pending_ = true;
  }
  if (resolve_pending_ && !paint_.stroking()) startSolve(true);
  // A suggested-regions preview shows its masks in place of the document's, until it is accepted or cancelled.
  const MaskSuggestionResult* preview = regionSuggestion();
  const std::uint64_t shown = preview ? preview->generation : 0;
  const engine::MaskImage& masks = preview ? preview->suggestion.masks : doc.masks.image;
  sync.masks(renderer_, masks, {shown, masks.regions}, doc);
  sync.regionWeights(renderer_, doc.vertex_weights, revisions.mask_weights);
  const FrameWeightsRevision frame{solve_revision_, views_.live_solves, revisions.mask_weights, clock_.frame()};
  if (sync.frameWeightsStale(frame)) {
    updateFrameWeights();
    sync.frameWeights(renderer_, frame_weights_, frame);
  }
  syncViewCaches(); // cells, cell values, compare weights, residual heat
  const RegionStylesRevision styles{styles_revision_, shown};
  sync.regionStyles(renderer_, styles, [this] { return regionStyles(); });
  const MarkerDotsRevision dots{.markers = revisions.markers,
                                .moves = marker_tool_.revision(),
                                .mask_weights = revisions.mask_weights,
                                .styles = styles,
                                .heat = views_.residuals_revision,
                                .heat_shown = display_.residual_heat,
                                .heat_side_by_side = display_.side_by_side};
  sync.markerDots(renderer_, dots, [this] { return markerDots(); });
}

void Studio::renderOffscreenViews() {
  if (!document_) return;
  const Document& doc = *document_;
  // At the sizes the layout gave them last frame.
  if (viewport_rect_.valid()) {
    render::ViewportRequest request;
    request.width = std::max(1, static_cast<int>(viewport_rect_.size().x));
    request.height = std::max(1, static_cast<int>(viewport_rect_.size().y));
    request.view = camera_.view();
    // Side by side: two panes of half the width share the camera.
    request.side_by_side = display_.side_by_side;
    const float pane_width = static_cast<float>(display_.side_by_side ? std::max(request.width / 2, 1) : request.width);
    request.projection = camera_.projection(pane_width / static_cast<float>(request.height));
    request.eye = camera_.eye();
    request.mask_opacity = display_.mask_opacity;
    request.wireframe = display_.wireframe;
    request.show_markers = display_.show_markers;
    request.marker_size_px = 9.0f * options_.ui_scale;
    viewport_texture_ = renderer_.renderViewport(request);
  }
  if (uv_camera_.rect.valid() && uv_camera_.zoom > 0.0f) {
    render::UvViewRequest request;
    const glm::vec2 size = uv_camera_.rect.size();
    request.width = std::max(1, static_cast<int>(size.x));
    request.height = std::max(1, static_cast<int>(size.y));
    // ndc = (uv - centre) * zoom / (size / 2)
    request.uv_to_ndc_scale = glm::vec2(2.0f * uv_camera_.zoom / size.x, 2.0f * uv_camera_.zoom / size.y);
    request.uv_to_ndc_offset = -uv_camera_.centre * request.uv_to_ndc_scale;
    request.mask_opacity = display_.mask_opacity;
    request.show_wireframe = display_.uv_wireframe;
    request.show_markers = display_.show_markers;
    request.marker_size_px = 8.0f * options_.ui_scale;
    request.show_cells = display_.marker_cells && doc.markers_complete;
    request.cell_colour = region_colours_[std::clamp(brush_.region, 0, doc.regionCount() - 1)];
    uv_texture_ = renderer_.renderUvView(request);
  }
}

std::vector<render::RegionStyle> Studio::regionStyles() const {
  std::vector<render::RegionStyle> styles;
  if (const MaskSuggestionResult* preview = regionSuggestion()) {
    // The suggested regions in the palette's colours, all visible: what Accept gives.
    for (int k = 0; k < preview->suggestion.masks.regions; ++k)
      styles.push_back({regionPaletteColour(k), true});
    return styles;
  }
  for (size_t k = 0; k < region_colours_.size(); ++k) {
    render::RegionStyle style;
    style.colour = region_colours_[k];
    style.visible = solo_region_ >= 0 ? static_cast<int>(k) == solo_region_ : region_visible_[k];
    styles.push_back(style);
  }
  return styles;
}

std::vector<render::MarkerDot> Studio::markerDots() const {
  std::vector<render::MarkerDot> dots;
  if (!document_) return dots;
  const Document& doc = *document_;
  const std::vector<render::RegionStyle> styles = regionStyles();
  // Previewing suggested regions, the dots mix the suggested regions' colours by their m_k(q).
  const MaskSuggestionResult* preview = regionSuggestion();
  const Eigen::MatrixXf& marker_weights = preview ? preview->marker_weights : doc.marker_weights;
  for (size_t q = 0; q < doc.marker_points.size(); ++q) {
    const MarkerSurfacePoint& point = doc.marker_points[q];
    if (point.face < 0) continue;
    render::MarkerDot dot;
    for (int c = 0; c < 3; ++c)
      dot.corners[c] = doc.rig.neutral.F(point.face, c);
    dot.barycentric = glm::vec3(point.barycentric.x(), point.barycentric.y(), point.barycentric.z());
    dot.uv = glm::vec2(doc.marker_uv(static_cast<Eigen::Index>(q), 0), doc.marker_uv(static_cast<Eigen::Index>(q), 1));
    // The marker's colour mixes the region colours by its m_k(q): what the localized solve will see.
    glm::vec3 colour(0.0f);
    float total = 0.0f;
    for (int k = 0; k < marker_weights.cols() && k < static_cast<int>(styles.size()) &&
                    static_cast<Eigen::Index>(q) < marker_weights.rows();
         ++k) {
      const float m = marker_weights(static_cast<Eigen::Index>(q), k) * (styles[k].visible ? 1.0f : 0.0f);
      colour += m * styles[k].colour;
      total += m;
    }
    dot.colour = total > 0.0f ? colour / total : glm::vec3(0.8f);
    const Eigen::Index markers = static_cast<Eigen::Index>(doc.marker_points.size());
    if (display_.residual_heat && views_.residuals.size() == markers)
      dot.colour = heatColour(views_.residuals[static_cast<Eigen::Index>(q)]); // how well this frame fits it
    dot.compare_colour = dot.colour;
    if (display_.residual_heat && display_.side_by_side)
      dot.compare_colour = views_.compare_residuals.size() == markers
                               ? heatColour(views_.compare_residuals[static_cast<Eigen::Index>(q)])
                               : glm::vec3(0.45f); // the global solve has not landed: no fit to show
    dot.highlighted = static_cast<int>(q) == marker_tool_.selected();
    dots.push_back(dot);
  }
  return dots;
}

void Studio::handleShortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) show_help_ = !show_help_;
  // A stroke cancelled with Esc stays cancelled until the button is released (the held button must not start
  // another stroke and paint a dab at the next frame).
  paint_.trackButton(ImGui::IsMouseDown(ImGuiMouseButton_Left));
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) && !paint_.cancel()) show_help_ = false;
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_O, false)) showOpenDialog();
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) requestQuit();
  if (!document_) return;
  Document& doc = *document_;
  for (int n = paint_.stroking() || !ctrl ? 0 : keyPresses(GLFW_KEY_Z); n > 0; --n) {
    if (shift)
      doc.undo.redo();
    else
      doc.undo.undo();
  }
  for (int n = paint_.stroking() || !ctrl ? 0 : keyPresses(GLFW_KEY_Y); n > 0; --n)
    doc.undo.redo();
  syncRegionUi(); // undo/redo may have added or removed a region
  if (ctrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    if (shift)
      showSaveAsDialog();
    else
      save();
  }
  if (ctrl) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) clock_.togglePlaying();
  if (const int n = keyPresses(GLFW_KEY_LEFT)) clock_.step(-n);
  if (const int n = keyPresses(GLFW_KEY_RIGHT)) clock_.step(n);
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false)) clock_.seek(0);
  if (ImGui::IsKeyPressed(GLFW_KEY_END, false)) clock_.seek(clock_.frameCount() - 1);
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false))
    camera_.frame(glm::vec3(doc.bounds_min.x(), doc.bounds_min.y(), doc.bounds_min.z()),
                  glm::vec3(doc.bounds_max.x(), doc.bounds_max.y(), doc.bounds_max.z()));
  if (ImGui::IsKeyPressed(GLFW_KEY_W, false)) display_.wireframe = !display_.wireframe;
  if (ImGui::IsKeyPressed(GLFW_KEY_B, false)) brush_.mode = engine::BrushMode::kPaint;
  if (ImGui::IsKeyPressed(GLFW_KEY_E, false)) brush_.mode = engine::BrushMode::kErase;
  if (ImGui::IsKeyPressed(GLFW_KEY_S, false)) brush_.mode = engine::BrushMode::kSmooth;
  if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) brush_.mode = engine::BrushMode::kFill;
  if (ImGui::IsKeyPressed(GLFW_KEY_X, false)) mirror_ = !mirror_;
  for (int n = keyPresses(GLFW_KEY_LEFT_BRACKET); n > 0; --n)
    brush_.radius = std::max(0.002f, brush_.radius / 1.15f);
  for (int n = keyPresses(GLFW_KEY_RIGHT_BRACKET); n > 0; --n)
    brush_.radius = std::min(0.5f, brush_.radius * 1.15f);
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME, false) && io.KeyAlt) fitUvView();
}

int Studio::keyPresses(int key) const {
  return (ImGui::IsKeyPressed(key, false) ? 1 : 0) + input_.repeats(key);
}

bool Studio::busy() const {
  return clock_.playing() || paint_.stroking() || marker_tool_.dragged() >= 0 || camera_tool_.orbiting() ||
         pending_open_.has_value() || solving() || exporting() || views_.compare_job.running() || placingMarkers() ||
         suggestingBasis() || readingBasisTake() || project_ui_.autosave.running() || suggestingRegions();
}

double Studio::idleSeconds() const {
  if (quit_ || settle_frames_ > 0 || !input_.empty() || clock_.playing() || paint_.stroking() ||
      marker_tool_.dragged() >= 0 || camera_tool_.orbiting() || pending_open_)
    return 0.0;
  if (busy()) return 0.25; // a job's progress bar; its end wakes the loop at once
  double wait = kIdleForever;
  // The autosave timer counts frame time: wake when it is due.
  const ProjectUiState& ui = project_ui_;
  if (document_ && options_.autosave_seconds > 0.0 && document_->undo.isModified() &&
      document_->undo.revision() != ui.autosaved_revision && !ui.recovery_offered)
    wait = std::max(0.05, options_.autosave_seconds - ui.dirty_seconds);
  return wait;
}

void Studio::frameTick(double seconds) {
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = seconds > 0.0 ? static_cast<float>(seconds) : 1e-4f;
  input_.feed(io); // one state change per key and button per frame: no tap is lost at a low frame rate
  // Input, a resize or running work: draw a few more frames before the loop may wait (ImGui settles layouts,
  // auto-sized windows and popups over two frames).
  const bool resized = io.DisplaySize.x != last_display_.x || io.DisplaySize.y != last_display_.y;
  last_display_ = io.DisplaySize;
  if (input_.fedEvents() || resized || busy())
    settle_frames_ = 3;
  else if (settle_frames_ > 0)
    --settle_frames_;
  handlePendingOpen(); // opens a requested project, or asks first when there are unsaved changes
  pollSolve();
  pollExport();
  pollRegionSuggestion();
  pollCompareSolve();
  tickProjectHandling(seconds);
  clock_.advance(seconds);
  syncRenderer();
  ImGui::NewFrame();
  handleShortcuts();
  drawUi();
  // Again for what the UI just did: a stroke's feed updates m_k(q) at once (ProjectSession::feedStroke), so the
  // current frame is re-solved and uploaded before this frame is drawn, not one frame later. The views are rendered
  // once, after it (the UI's image items show their textures when ImGui's draw lists are drawn).
  syncRenderer();
  renderOffscreenViews();
  ImGui::Render();
  saveSettingsIfChanged();
}

bool Studio::save() {
  if (!document_) return false;
  return saveAs(document_->project.file);
}

bool Studio::saveAs(const std::filesystem::path& path) {
  if (!document_) return false;
  const std::filesystem::path old_file = document_->project.file;
  const engine::Status status = engine::saveProjectSession(*document_, path);
  if (!status) {
    setError("could not save: " + status.text());
    return false;
  }
  error_.clear();
  afterSave(old_file);
  return true;
}

void Studio::requestQuit() {
  // With popups off (tests) the guard still waits; the test answers with resolveGuard().
  if (document_ && document_->undo.isModified()) {
    project_ui_.guard = GuardAction::kQuit;
    project_ui_.guard_popup = true;
    return;
  }
  quit_ = true;
}

glm::vec2 Studio::uvToScreen(const glm::vec2& uv) const {
  return uv_camera_.uvToScreen(uv);
}

glm::vec2 Studio::screenToUv(const glm::vec2& screen) const {
  return uv_camera_.screenToUv(screen);
}

void Studio::fitUvView() {
  uv_camera_.fit();
}

} // namespace studio
