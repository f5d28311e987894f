// Studio panels: the fixed layout, the menu bar, the sidebar (project, regions, brush, display), the timeline and
// the help overlay.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>
#include <string>
#include <utility>
#include <vector>

#include "engine/solve/fit_report.h"
#include "studio.h"

namespace studio {
namespace {

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;

void placeWindow(const ScreenRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.min.x, rect.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.size().x, rect.size().y), ImGuiCond_Always);
}

ImU32 toU32(const glm::vec3& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

// Puts the next item, `width` pixels wide, on the current line when it fits there, else on a new line.
void sameLineIfFits(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

const char* modeName(engine::BrushMode mode) {
  switch (mode) {
  case engine::BrushMode::kPaint:
    return "Paint";
  case engine::BrushMode::kErase:
    return "Erase";
  case engine::BrushMode::kSmooth:
    return "Smooth";
  case engine::BrushMode::kFill:
    return "Fill";
  }
  return "?";
}

} // namespace

void Studio::drawUi() {
  const ImGuiIO& io = ImGui::GetIO();
  const float s = options_.ui_scale;
  drawMenuBar();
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
  drawTimeline({{left, mid_bottom}, {W, H}});
  if (show_help_) drawHelp();
  drawDialogs();
}

void Studio::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    drawFileMenuItems();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const bool can_undo = document_ && document_->undo.canUndo() && !stroke_;
    const bool can_redo = document_ && document_->undo.canRedo() && !stroke_;
    // The step's name, e.g. "Undo Accept suggested jawOpen" (the ## suffix keeps the item's id stable).
    const std::string undo = "Undo " + (can_undo ? document_->undo.undoLabel() : std::string()) + "##undo";
    const std::string redo = "Redo " + (can_redo ? document_->undo.redoLabel() : std::string()) + "##redo";
    if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, can_undo)) document_->undo.undo();
    if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, can_redo)) document_->undo.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Wireframe", "W", &display_.wireframe);
    ImGui::MenuItem("Markers", nullptr, &display_.show_markers);
    ImGui::MenuItem("UV layout", nullptr, &display_.uv_wireframe);
    if (ImGui::MenuItem("Fit UV view")) fitUvView();
    ImGui::Separator();
    ImGui::MenuItem("Shortcuts", "F1", &show_help_);
    ImGui::EndMenu();
  }
  // Document name and state on the right.
  if (document_) {
    const std::string name = document_->project.file.filename().string() + (document_->undo.isModified() ? " *" : "");
    const float width = ImGui::CalcTextSize(name.c_str()).x;
    ImGui::SameLine(ImGui::GetWindowWidth() - width - 16.0f * options_.ui_scale);
    ImGui::TextDisabled("%s", name.c_str());
  }
  ImGui::EndMainMenuBar();
}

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
  Document& doc = *document_;
  if (ImGui::CollapsingHeader("Project", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextUnformatted(doc.project.file.filename().string().c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", doc.project.file.string().c_str());
    ImGui::TextDisabled("%d vertices, %d shapes", doc.rig.vertexCount(), doc.rig.shapeCount());
    ImGui::TextDisabled("%zu face markers, %dx%d masks", doc.project.face_markers.size(), doc.masks.width(),
                        doc.masks.height());
    ImGui::TextDisabled("solve: %s", engine::solveModeName(doc.project.mode));
    if (ImGui::Button(doc.undo.isModified() ? "Save *" : "Save")) save();
    ImGui::SameLine();
    if (ImGui::Button("Save As...")) showSaveAsDialog();
  }
  if (ImGui::CollapsingHeader("Regions", ImGuiTreeNodeFlags_DefaultOpen)) drawRegions();
  if (project_ui_.open_basis_panel) ImGui::SetNextItemOpen(true);
  project_ui_.open_basis_panel = false;
  if (ImGui::CollapsingHeader("Basis")) drawBasis();
  if (ImGui::CollapsingHeader("Markers")) drawMarkers();
  if (ImGui::CollapsingHeader("Brush", ImGuiTreeNodeFlags_DefaultOpen)) drawBrush();
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderFloat("Mask opacity", &display_.mask_opacity, 0.0f, 1.0f, "%.2f");
    ImGui::Checkbox("Wireframe", &display_.wireframe);
    ImGui::SameLine();
    ImGui::Checkbox("Markers", &display_.show_markers);
    ImGui::Checkbox("UV layout", &display_.uv_wireframe);
    drawViewSettings(); // cells, residual heat, side by side, marker drag (studio_views.cpp)
  }
  ImGui::End();
}

void Studio::drawRegions() {
  syncRegionUi();
  Document& doc = *document_;
  const int regions = doc.regionCount();
  for (int k = 0; k < regions; ++k) {
    ImGui::PushID(k);
    glm::vec3& colour = region_colours_[k];
    if (ImGui::ColorEdit3("##colour", &colour.r, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_NoLabel))
      styles_dirty_ = true;
    ImGui::SameLine();
    bool visible = region_visible_[k];
    if (ImGui::Checkbox("##visible", &visible)) {
      region_visible_[k] = visible;
      styles_dirty_ = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Show / hide");
    ImGui::SameLine();
    const bool solo = solo_region_ == k;
    if (solo) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.15f, 1.0f));
    if (ImGui::SmallButton("S")) {
      solo_region_ = solo ? -1 : k;
      styles_dirty_ = true;
    }
    if (solo) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Solo");
    ImGui::SameLine();
    if (ImGui::Selectable(doc.masks.region_names[k].c_str(), brush_.region == k)) brush_.region = k;
    ImGui::PopID();
  }
  if (ImGui::Button("+ Add")) addRegion();
  ImGui::SameLine();
  ImGui::BeginDisabled(regions < 2);
  if (ImGui::Button("- Remove")) removeRegion(brush_.region);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Suggest regions...")) showSuggestRegions();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Suggest K region masks from the rig's deformation, previewed before they replace these");
  // Rename the selected region; one undo step when the field is left after an edit.
  // The field shows the selected region's name unless it is being typed in (a region edit or an undo may have
  // changed the name or the selection).
  if (!rename_typing_ && brush_.region < regions &&
      (rename_region_ != brush_.region || doc.masks.region_names[brush_.region] != rename_buffer_)) {
    rename_region_ = brush_.region;
    std::snprintf(rename_buffer_, sizeof rename_buffer_, "%s", doc.masks.region_names[brush_.region].c_str());
  }
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputText("##rename", rename_buffer_, sizeof rename_buffer_);
  rename_typing_ = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    if (!renameRegion(rename_region_, rename_buffer_)) rename_region_ = -1; // restore the old name next frame
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rename the selected region");
  ImGui::TextDisabled("click a region to paint it");
  drawRegionShapes();
}

void Studio::drawRegionShapes() {
  const Document& doc = *document_;
  const int k = brush_.region;
  const std::vector<RegionShapeRow> rows = regionShapeRows(doc, k);
  if (rows.empty()) return;
  const std::string title = "Shapes solved in " + doc.masks.region_names[static_cast<size_t>(k)] + "###regionshapes";
  if (!ImGui::TreeNode(title.c_str())) return;
  // Each shape with its region influence: the share of its deformation under this region's mask. A greyed shape is
  // not solved here (its weight is 0 and it is not exported for the region).
  for (const RegionShapeRow& row : rows) {
    if (row.solved)
      ImGui::Text("%-16s %5.1f%%", row.name.c_str(), 100.0 * row.influence);
    else
      ImGui::TextDisabled("%-16s %5.1f%%", row.name.c_str(), 100.0 * row.influence);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(row.solved
                            ? "solved here: %.1f%% of its deformation is under this region (min influence %.0f%%)"
                            : "not solved here: %.1f%% of its deformation is under this region, below the min "
                              "influence of %.0f%% (or excluded): its weight is 0 and it is not exported",
                        100.0 * row.influence, 100.0 * doc.project.min_influence);
  }
  ImGui::TreePop();
}

void Studio::drawBrush() {
  const engine::BrushMode modes[] = {engine::BrushMode::kPaint, engine::BrushMode::kErase, engine::BrushMode::kSmooth,
                                     engine::BrushMode::kFill};
  for (int m = 0; m < 4; ++m) {
    if (m > 0) ImGui::SameLine();
    const bool on = brush_.mode == modes[m];
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(modeName(modes[m]))) brush_.mode = modes[m];
    if (on) ImGui::PopStyleColor();
  }
  ImGui::SliderFloat("Radius", &brush_.radius, 0.002f, 0.25f, "%.3f UV", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("Strength", &brush_.strength, 0.0f, 1.0f, "%.2f");
  ImGui::SliderFloat("Hardness", &brush_.hardness, 0.0f, 1.0f, "%.2f");
  if (brush_.mode == engine::BrushMode::kFill)
    ImGui::SliderFloat("Tolerance", &brush_.fill_tolerance, 0.0f, 1.0f, "%.2f");
  ImGui::Checkbox("Mirror (X)", &mirror_);
  if (document_) {
    const engine::MaskUndoStack& undo = document_->undo;
    ImGui::TextDisabled("undo %d / redo %d  (%.1f MB)", undo.undoCount(), undo.redoCount(),
                        static_cast<double>(undo.bytes()) / (1024.0 * 1024.0));
  }
}

void Studio::drawTimeline(const ScreenRect& rect) {
  placeWindow(rect);
  ImGui::Begin("Timeline", nullptr, kPanelFlags | ImGuiWindowFlags_NoScrollbar);
  if (!document_) {
    ImGui::TextDisabled("no project");
    ImGui::End();
    return;
  }
  Document& doc = *document_;
  const float s = options_.ui_scale;
  // Take picker.
  ImGui::SetNextItemWidth(200.0f * s);
  // The project's takes and the basis takes (the training take: scrub it to pick a pose's frame).
  const std::vector<std::filesystem::path> takes = timelineTakes(doc.project);
  const std::string current = timeline_take_.empty() ? "(no takes)" : timeline_take_.filename().string();
  if (ImGui::BeginCombo("##take", current.c_str())) {
    for (int t = 0; t < static_cast<int>(takes.size()); ++t) {
      const bool basis_only = t >= static_cast<int>(doc.project.takes.size());
      const std::string label =
          takes[t].filename().string() + (basis_only ? "  (basis)" : "") + "##" + takes[t].string();
      if (ImGui::Selectable(label.c_str(), t == take_index_)) selectTake(t);
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("|<")) clock_.seek(0);
  ImGui::SameLine();
  if (ImGui::Button("<")) clock_.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(clock_.playing() ? "Pause" : "Play", ImVec2(60.0f * s, 0.0f))) clock_.togglePlaying();
  ImGui::SameLine();
  if (ImGui::Button(">")) clock_.step(1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) clock_.seek(clock_.frameCount() - 1);
  ImGui::SameLine();
  ImGui::Checkbox("Loop", &clock_.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f * s);
  static const float kSpeeds[] = {0.25f, 0.5f, 1.0f, 2.0f};
  static const char* kSpeedNames[] = {"0.25x", "0.5x", "1x", "2x"};
  int speed = 2;
  for (int i = 0; i < 4; ++i)
    if (std::abs(clock_.speed - kSpeeds[i]) < 1e-6) speed = i;
  if (ImGui::Combo("##speed", &speed, kSpeedNames, 4)) clock_.speed = kSpeeds[speed];
  // The status parts go on the same line while they fit and wrap to the next one otherwise (never clipped).
  char text[160];
  std::snprintf(text, sizeof text, "frame %d / %d  %.2f s @ %.0f fps", clock_.frame(),
                std::max(clock_.frameCount() - 1, 0), clock_.time(), clock_.rate());
  sameLineIfFits(ImGui::CalcTextSize(text).x);
  ImGui::TextUnformatted(text);
  const float bar = 160.0f * s;
  if (solve_job_.running()) {
    sameLineIfFits(bar);
    ImGui::ProgressBar(static_cast<float>(solve_job_.progress()), ImVec2(bar, 0.0f), "solving...");
  } else if (solve_ && solve_->status.ok()) {
    std::snprintf(text, sizeof text, "solved %d frames in %.2f s, fit %.2f mm", solve_->frame_count, solve_->seconds,
                  solve_->summary.mean_fit_rms);
    sameLineIfFits(ImGui::CalcTextSize(text).x);
    ImGui::TextDisabled("%s", text);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "%s\n(the weighted marker residual, mean over the frames of the regions that weight a marker)",
          engine::fitReport(solve_->summary, solve_->setup ? solve_->setup->region_names : doc.masks.region_names)
              .c_str());
  } else if (solve_ && !solve_->shapes_without_pose.empty()) {
    std::snprintf(text, sizeof text, "not solved: %zu shape%s without a pose", solve_->shapes_without_pose.size(),
                  solve_->shapes_without_pose.size() == 1 ? "" : "s");
    sameLineIfFits(ImGui::CalcTextSize(text).x);
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", text);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", solve_->status.text().c_str());
  } else if (solve_) {
    sameLineIfFits(ImGui::CalcTextSize("solve failed").x);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "solve failed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", solve_->status.text().c_str());
  }
  if (export_job_.running()) {
    sameLineIfFits(bar);
    ImGui::ProgressBar(static_cast<float>(export_job_.progress()), ImVec2(bar, 0.0f), "exporting...");
  } else if (!export_message_.empty()) {
    sameLineIfFits(ImGui::CalcTextSize(export_message_.c_str()).x);
    ImGui::TextDisabled("%s", export_message_.c_str());
  }
  // Scrub bar with the weight curves behind it, and the head-marker fit in a strip under it.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool head_fit = !headFit().empty() && static_cast<int>(headFit().size()) == clock_.frameCount();
  const float strip = head_fit ? 18.0f * s : 0.0f;
  const float spacing = head_fit ? ImGui::GetStyle().ItemSpacing.y : 0.0f;
  drawWeightCurves(glm::vec2(avail.x, std::max(avail.y - strip - spacing, 30.0f * s)));
  if (head_fit) drawHeadFitStrip(glm::vec2(avail.x, strip));
  ImGui::End();
}

void Studio::drawWeightCurves(const glm::vec2& size) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##scrub", ImVec2(size.x, size.y));
  const int frames = clock_.frameCount();
  if (ImGui::IsItemActive() && frames > 0) {
    const float t = (ImGui::GetIO().MousePos.x - origin.x) / std::max(size.x, 1.0f);
    clock_.seek(static_cast<int>(std::lround(t * (frames - 1))));
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 end(origin.x + size.x, origin.y + size.y);
  draw->AddRectFilled(origin, end, IM_COL32(24, 25, 28, 255), 3.0f);
  if (frames <= 1) return;
  auto frameX = [&](double f) { return origin.x + static_cast<float>(f / (frames - 1)) * size.x; };
  // Second ticks.
  const double rate = clock_.rate();
  for (int f = 0; f < frames; f += std::max(1, static_cast<int>(std::lround(rate)))) {
    draw->AddLine(ImVec2(frameX(f), origin.y), ImVec2(frameX(f), end.y), IM_COL32(48, 50, 56, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%d", f);
    draw->AddText(ImVec2(frameX(f) + 3.0f, end.y - ImGui::GetTextLineHeight() - 1.0f), IM_COL32(110, 114, 122, 255),
                  label);
  }
  // The brush region's curves: one line per shape that moves, in a colour per shape.
  if (hasSolve() && solve_->frame_count == frames && document_ && solve_->shape_count == document_->rig.shapeCount()) {
    const int shapes = solve_->shape_count;
    const int region = std::min(brush_.region, solve_->region_count - 1);
    // At most one point per 3 pixels: keeps the draw list small (16-bit indices) and the curves readable.
    const int step = std::max(1, frames / std::max(1, static_cast<int>(size.x / 3.0f)));
    // The region's four most expressive shapes, with a legend: ranked by the peak of a 1/4 s moving average, so
    // sustained expressions win over frame-to-frame solver noise.
    std::vector<std::pair<float, int>> busiest;
    const int window = std::max(1, static_cast<int>(clock_.rate() / 4.0));
    for (int i = 0; i < shapes; ++i) {
      const auto row = solve_->weights.row(static_cast<Eigen::Index>(region) * shapes + i);
      float sum = 0.0f, peak = 0.0f;
      for (int f = 0; f < frames; ++f) {
        sum += row(f) - (f >= window ? row(f - window) : 0.0f);
        peak = std::max(peak, sum / static_cast<float>(window));
      }
      if (peak > 0.05f) busiest.push_back({peak, i});
    }
    std::sort(busiest.rbegin(), busiest.rend());
    busiest.resize(std::min<size_t>(busiest.size(), 4));
    std::vector<ImVec2> points;
    float legend_x = origin.x + 6.0f;
    for (size_t n = 0; n < busiest.size(); ++n) {
      const int i = busiest[n].second;
      const auto row = solve_->weights.row(static_cast<Eigen::Index>(region) * shapes + i);
      const ImU32 colour = toU32(regionPaletteColour(static_cast<int>(n) + 4), 0.9f);
      points.clear();
      for (int f = 0; f < frames; f += step)
        points.push_back(ImVec2(frameX(f), end.y - 4.0f - std::clamp(row(f), 0.0f, 1.0f) * (size.y - 8.0f)));
      draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, 1.5f);
      const std::string label = solve_->region_count > 1 || document_->regionCount() == 1
                                    ? document_->masks.region_names[std::min(region, document_->regionCount() - 1)] +
                                          "/" + document_->rig.shapes[i].name
                                    : document_->rig.shapes[i].name;
      draw->AddText(ImVec2(legend_x, origin.y + 3.0f), colour, label.c_str());
      legend_x += ImGui::CalcTextSize(label.c_str()).x + 14.0f;
    }
  }
  // Playhead.
  const float x = frameX(clock_.frame());
  draw->AddLine(ImVec2(x, origin.y), ImVec2(x, end.y), IM_COL32(255, 190, 60, 255), 2.0f);
}

void Studio::drawHelp() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.94f);
  ImGui::Begin("Shortcuts (F1)", &show_help_,
               ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  static const char* kRows[][2] = {
      {"Alt + LMB / RMB drag", "orbit (viewport)"},
      {"LMB drag (viewport)", "paint on the head"},
      {"MMB / Alt + MMB drag", "pan"},
      {"Wheel / Alt + RMB drag", "zoom"},
      {"F", "frame the head"},
      {"LMB drag (UV view)", "paint (with Move markers on: move the marker under it)"},
      {"Shift + LMB drag (UV view)", "move the marker dot under the cursor"},
      {"MMB drag / wheel (UV view)", "pan / zoom"},
      {"B / E / S / G", "paint / erase / smooth / fill"},
      {"[  ]", "brush radius"},
      {"X", "mirror painting"},
      {"Ctrl+Z / Ctrl+Shift+Z", "undo / redo (one stroke)"},
      {"Space", "play / pause"},
      {"Left / Right", "step one frame"},
      {"Home / End", "first / last frame"},
      {"W", "wireframe"},
      {"Ctrl+S / Ctrl+Shift+S", "save / save as"},
      {"Ctrl+O", "open (or drop a project on the window)"},
      {"Esc", "cancel the stroke / close help"},
      {"F1", "this help"},
  };
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const auto& row : kRows) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextColored(ImVec4(1.0f, 0.78f, 0.35f, 1.0f), "%s", row[0]);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(row[1]);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void Studio::drawDialogs() {
  drawProjectDialogs();
  drawSuggestionWindow();
  drawSuggestRegions();
}

} // namespace studio
