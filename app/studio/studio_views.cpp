// Studio views: the 3D viewport and the UV view (images of the renderer's offscreen framebuffers) and the mouse
// input they receive - camera moves, paint strokes (in the UV view, or on the mesh through a ray cast) turned into
// engine::StrokeSamples, marker drags - and their overlays (brush, cell tooltip, residual legend, pane labels).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include "engine/project/surface_uv.h"
#include "studio.h"

namespace studio {
namespace {

constexpr ImGuiWindowFlags kViewFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                        ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar |
                                        ImGuiWindowFlags_NoScrollWithMouse;

ImTextureID textureId(std::uintptr_t texture) {
  return reinterpret_cast<ImTextureID>(texture);
}

// The canvas of a view: its rectangle, the image, and an invisible button that takes the mouse.
ScreenRect canvas(const char* id, std::uintptr_t texture) {
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 8.0f);
  size.y = std::max(size.y, 8.0f);
  if (texture != 0) {
    // GL textures have row 0 at the bottom.
    ImGui::Image(textureId(texture), size, ImVec2(0, 1), ImVec2(1, 0));
    ImGui::SetCursorScreenPos(pos);
  }
  ImGui::InvisibleButton(id, size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  return {{pos.x, pos.y}, {pos.x + size.x, pos.y + size.y}};
}

void overlayText(ImDrawList* draw, const ImVec2& at, ImU32 colour, const char* text) {
  draw->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 160), text);
  draw->AddText(at, colour, text);
}

ImU32 toU32(const glm::vec3& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha));
}

// The ray through a screen point of a pane: origin on the near plane, direction towards the far plane (model space).
void paneRay(const OrbitCamera& camera, const ScreenRect& pane, const glm::vec2& screen, glm::vec3& origin,
             glm::vec3& direction) {
  const glm::vec2 size = pane.size();
  const glm::mat4 inverse = glm::inverse(camera.projection(size.x / std::max(size.y, 1.0f)) * camera.view());
  const float x = 2.0f * (screen.x - pane.min.x) / std::max(size.x, 1.0f) - 1.0f;
  const float y = 1.0f - 2.0f * (screen.y - pane.min.y) / std::max(size.y, 1.0f);
  const glm::vec4 near_point = inverse * glm::vec4(x, y, -1.0f, 1.0f),
                  far_point = inverse * glm::vec4(x, y, 1.0f, 1.0f);
  origin = glm::vec3(near_point) / near_point.w;
  direction = glm::vec3(far_point) / far_point.w - origin;
}

} // namespace

// [SECTION] 3D viewport

int Studio::viewportPaneAt(const glm::vec2& screen) const {
  const ScreenRect& r = viewport_rect_;
  if (!r.valid() || screen.x < r.min.x || screen.x >= r.max.x || screen.y < r.min.y || screen.y >= r.max.y) return -1;
  if (!display_.side_by_side) return 1;
  return screen.x < viewportPane(0).max.x ? 0 : 1;
}

ScreenRect Studio::viewportPane(int pane) const {
  // The same split as the renderer's: the left pane is floor(width / 2) pixels wide.
  ScreenRect r = viewport_rect_;
  if (!display_.side_by_side) return r;
  const float left = std::floor(r.size().x / 2.0f);
  if (pane == 0)
    r.max.x = r.min.x + left;
  else
    r.min.x = r.min.x + left;
  return r;
}

void Studio::prepareRayCast(int pane) {
  Document& doc = *document_;
  const engine::Mesh& mesh = doc.rig.neutral;
  if (!views_.ray_cast_built) {
    views_.ray_cast.build(mesh.V, mesh.F);
    views_.ray_cast_built = true;
    views_.ray_surface_key.clear();
  }
  // The surface as the pane shows it: the left pane of side by side blends the global weights.
  const bool compare = display_.side_by_side && pane == 0;
  const Eigen::MatrixXf& weights = compare ? views_.compare_weights : frame_weights_;
  char key[128];
  std::snprintf(key, sizeof key, "%d/%d/%llu/%d/%d", compare ? 0 : 1, clock_.frame(),
                static_cast<unsigned long long>(doc.mask_weights_revision), views_.live_solves,
                compare && views_.compare ? 1 : 0);
  if (views_.ray_surface_key == key) return;
  views_.ray_surface_key = key;
  const bool neutral = weights.size() == 0 || weights.cwiseAbs().maxCoeff() == 0.0f ||
                       weights.rows() != doc.vertex_weights.cols() || weights.cols() != doc.rig.shapeCount();
  if (neutral) {
    views_.ray_cast.refit(mesh.V);
    return;
  }
  // The CPU blend of the same weights the GPU draws (LocalizedBlend is the engine's reference for the shader).
  if (!views_.cpu_blend || views_.cpu_blend->regionCount() != doc.vertex_weights.cols()) {
    views_.cpu_blend = std::make_unique<engine::LocalizedBlend>(doc.rig, doc.vertex_weights);
    views_.cpu_blend_revision = doc.mask_weights_revision;
  } else if (views_.cpu_blend_revision != doc.mask_weights_revision) {
    views_.cpu_blend->setRegionWeights(doc.vertex_weights);
    views_.cpu_blend_revision = doc.mask_weights_revision;
  }
  views_.blended.resize(mesh.vertexCount(), 3);
  views_.cpu_blend->evaluate(weights, views_.blended);
  views_.ray_cast.refit(views_.blended);
}

std::optional<glm::vec2> Studio::viewportSurfaceUv(const glm::vec2& screen) {
  if (!document_) return std::nullopt;
  const int pane = stroke_ && views_.stroke_pane >= 0 ? views_.stroke_pane : viewportPaneAt(screen);
  if (pane < 0) return std::nullopt;
  // During a stroke the surface stays as it was at the stroke's start (the live re-solve moves the face under it).
  if (!stroke_) prepareRayCast(pane);
  glm::vec3 origin, direction;
  paneRay(camera_, viewportPane(pane), screen, origin, direction);
  const engine::RayHit hit = views_.ray_cast.cast(Eigen::Vector3f(origin.x, origin.y, origin.z),
                                                  Eigen::Vector3f(direction.x, direction.y, direction.z), 1.0f);
  const std::optional<Eigen::Vector2f> uv =
      engine::surfaceUv(document_->rig.neutral, document_->rig.paintable_faces, hit);
  if (!uv) return std::nullopt;
  return glm::vec2(uv->x(), uv->y());
}

void Studio::viewportInput() {
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  if (hovered && io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
  const bool owns_stroke = stroke_ && views_.stroke_pane >= 0;
  if (!active) {
    views_.orbiting = false;
    if (owns_stroke) paintInput(false, std::nullopt);
    return;
  }
  const ImVec2 d = io.MouseDelta;
  const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left);
  // Camera first: Alt+LMB / RMB orbit, MMB pan, Alt+RMB zoom (Maya); a drag that began as a camera move stays one.
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.KeyAlt) views_.orbiting = true;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    camera_.pan(d.x, d.y, viewport_rect_.size().y);
  } else if (io.KeyAlt && ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    camera_.zoom((d.x + d.y) * 0.02f);
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || (left && views_.orbiting)) {
    camera_.orbit(d.x, d.y);
  } else if (left && (owns_stroke || !stroke_)) {
    // LMB on the head paints: the ray through the cursor gives the surface point, its triangle a UV.
    if (!stroke_) {
      views_.stroke_pane = viewportPaneAt(mouse);
      if (views_.stroke_pane < 0) return;
      prepareRayCast(views_.stroke_pane);
    }
    paintInput(true, viewportSurfaceUv(mouse));
    return;
  }
  if (owns_stroke && !left) paintInput(false, std::nullopt);
}

void Studio::drawViewport(const ScreenRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.min.x, rect.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.size().x, rect.size().y), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr, kViewFlags | ImGuiWindowFlags_NoTitleBar);
  ImGui::PopStyleVar();
  viewport_rect_ = canvas("##viewport", document_ ? viewport_texture_ : 0);
  if (document_) viewportInput();
  // Overlays: the view's name, the frame, the error banner.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float pad = 8.0f * options_.ui_scale;
  const ImVec2 corner(viewport_rect_.min.x + pad, viewport_rect_.min.y + pad);
  if (document_) {
    char text[192];
    if (display_.side_by_side) {
      // Figure 2 of the paper: the same frame, one camera, global solve left and localized solve right.
      const ScreenRect right = viewportPane(1);
      draw->AddLine(ImVec2(right.min.x, right.min.y), ImVec2(right.min.x, right.max.y), IM_COL32(10, 10, 12, 255),
                    2.0f * options_.ui_scale);
      std::snprintf(text, sizeof text, "global (1 region, all markers)%s  |  frame %d",
                    hasCompareSolve() ? "" : (views_.compare_job.running() ? "  solving..." : "  no solve"),
                    clock_.frame());
      overlayText(draw, corner, IM_COL32(200, 205, 215, 255), text);
      std::snprintf(text, sizeof text, "localized (%d regions)", document_->regionCount());
      overlayText(draw, ImVec2(right.min.x + pad, corner.y), IM_COL32(200, 205, 215, 255), text);
    } else {
      std::snprintf(text, sizeof text, "Perspective  |  localized blend (GPU)  |  frame %d", clock_.frame());
      overlayText(draw, corner, IM_COL32(200, 205, 215, 255), text);
    }
    if (ImGui::IsItemHovered() && !ImGui::GetIO().KeyAlt && !views_.orbiting) {
      // The brush as a screen circle of its UV radius at the UV view's scale would mislead here: show the cursor.
      const ImVec2 m = ImGui::GetIO().MousePos;
      draw->AddCircle(m, 5.0f * options_.ui_scale, IM_COL32(255, 255, 255, 200), 16, 1.5f);
    }
  } else if (error_.empty()) {
    const char* text = "Open a project: File > Open, or drop a project.json here";
    const ImVec2 size = ImGui::CalcTextSize(text);
    const glm::vec2 c = 0.5f * (viewport_rect_.min + viewport_rect_.max);
    overlayText(draw, ImVec2(c.x - size.x * 0.5f, c.y), IM_COL32(170, 175, 185, 255), text);
  }
  if (!error_.empty()) {
    const float width = viewport_rect_.size().x - 2.0f * pad;
    const ImVec2 at(viewport_rect_.min.x + pad,
                    viewport_rect_.min.y + pad + (document_ ? 24.0f : 0.0f) * options_.ui_scale);
    ImGui::SetCursorScreenPos(at);
    ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.45f, 0.10f, 0.10f, 0.92f));
    ImGui::BeginChild("##error", ImVec2(width, ImGui::GetTextLineHeightWithSpacing() * 3.2f), true,
                      ImGuiWindowFlags_NoScrollbar);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted("Error");
    ImGui::TextUnformatted(error_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    ImGui::PopStyleColor();
    if (ImGui::IsItemClicked()) error_.clear();
  }
  if (!warnings_.empty() && error_.empty()) {
    // Problems the project opened with anyway (an unreadable mask file); a click dismisses them.
    const float width = viewport_rect_.size().x - 2.0f * pad;
    const float lines = 1.2f + 1.2f * static_cast<float>(warnings_.size()) * 2.0f;
    ImGui::SetCursorScreenPos(
        ImVec2(viewport_rect_.min.x + pad, viewport_rect_.min.y + pad + 24.0f * options_.ui_scale));
    ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.42f, 0.30f, 0.05f, 0.92f));
    ImGui::BeginChild("##warning", ImVec2(width, ImGui::GetTextLineHeightWithSpacing() * lines), true,
                      ImGuiWindowFlags_NoScrollbar);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted("Warning");
    for (const std::string& warning : warnings_)
      ImGui::TextUnformatted(warning.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
    ImGui::PopStyleColor();
    if (ImGui::IsItemClicked()) warnings_.clear();
  }
  ImGui::End();
}

// [SECTION] UV view

int Studio::markerAt(const glm::vec2& screen) const {
  const Document& doc = *document_;
  int nearest = -1;
  float best = 7.0f * options_.ui_scale;
  for (int q = 0; q < static_cast<int>(doc.marker_points.size()) && q < doc.marker_uv.rows(); ++q) {
    if (doc.marker_points[q].face < 0) continue;
    const float d = glm::length(uvToScreen({doc.marker_uv(q, 0), doc.marker_uv(q, 1)}) - screen);
    if (d < best) best = d, nearest = q;
  }
  return nearest;
}

void Studio::markerDragInput(bool hovered, bool active, const glm::vec2& mouse) {
  Document& doc = *document_;
  const ImGuiIO& io = ImGui::GetIO();
  if (views_.drag_marker < 0) {
    // A click on a marker dot (not Alt, no stroke) grabs it, with the marker tool on or Shift held.
    if (!hovered || stroke_ || io.KeyAlt || !(display_.drag_markers || io.KeyShift) || !display_.show_markers ||
        !ImGui::IsMouseClicked(ImGuiMouseButton_Left))
      return;
    const int q = markerAt(mouse);
    if (q < 0) return;
    views_.drag_marker = q;
    views_.drag_before = ProjectPoses::of(doc.project);
    views_.drag_offset = glm::vec2(doc.marker_uv(q, 0), doc.marker_uv(q, 1)) - screenToUv(mouse);
    selected_marker_ = q;
    markers_dirty_ = true;
    return;
  }
  const int q = views_.drag_marker;
  const std::string& name = doc.project.face_markers[q];
  if (active && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    // Follow the mouse, but only over the paintable layout: a marker off it would have no cell and no surface point.
    const glm::vec2 uv = screenToUv(mouse) + views_.drag_offset;
    const engine::UvCoverage& coverage = doc.coverage;
    if (uv.x < 0.0f || uv.x >= 1.0f || uv.y <= 0.0f || uv.y > 1.0f || coverage.covered.empty()) return;
    const int x = std::min(static_cast<int>(uv.x * coverage.width), coverage.width - 1);
    const int y = std::min(static_cast<int>((1.0f - uv.y) * coverage.height), coverage.height - 1);
    if (!coverage.at(x, y)) return;
    doc.project.marker_uv[name] = Eigen::Vector2d(uv.x, uv.y);
    doc.marker_uv.row(q) << uv.x, uv.y;
    markers_dirty_ = true;
    return;
  }
  // Released: one undo step (ProjectEditCommand bumps project_revision, so the cells, m_k(q) and the solve follow).
  const Eigen::Vector2d before =
      views_.drag_before->marker_uv.count(name) ? views_.drag_before->marker_uv.at(name) : Eigen::Vector2d(-1.0, -1.0);
  const auto now = doc.project.marker_uv.find(name);
  if (now != doc.project.marker_uv.end() && now->second != before)
    doc.undo.pushCommand(std::make_unique<ProjectEditCommand>(&doc, std::move(*views_.drag_before), "Move " + name));
  views_.drag_before.reset();
  views_.drag_marker = -1;
  markers_dirty_ = true;
}

void Studio::drawUvView(const ScreenRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.min.x, rect.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.size().x, rect.size().y), ImGuiCond_Always);
  ImGui::Begin("UV / Masks", nullptr, kViewFlags);
  if (!document_) {
    ImGui::TextDisabled("no project");
    uv_rect_ = {};
    ImGui::End();
    return;
  }
  Document& doc = *document_;
  if (ImGui::SmallButton("Fit")) fitUvView();
  ImGui::SameLine();
  ImGui::Checkbox("Cells", &display_.marker_cells);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Voronoi cells of the markers, coloured by m_k(q) of the brush region");
  ImGui::SameLine();
  if (ImGui::Checkbox("Heat", &display_.residual_heat)) markers_dirty_ = views_.residuals_dirty = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Marker dots coloured by the current frame's fit |S w - t| (mm)");
  ImGui::SameLine();
  const int region = std::clamp(brush_.region, 0, doc.regionCount() - 1);
  const glm::vec3 c = region_colours_[region];
  ImGui::ColorButton("##brushcolour", ImVec4(c.r, c.g, c.b, 1.0f), ImGuiColorEditFlags_NoTooltip,
                     ImVec2(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight()));
  ImGui::SameLine();
  const char* modes[] = {"Paint", "Erase", "Smooth", "Fill"};
  ImGui::Text("%s %s  r %.3f  %s", modes[static_cast<int>(brush_.mode)], doc.masks.region_names[region].c_str(),
              brush_.radius, mirror_ ? "mirror" : "");
  uv_rect_ = canvas("##uvview", uv_zoom_ > 0.0f ? uv_texture_ : 0);
  if (uv_zoom_ <= 0.0f) fitUvView();
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  if (hovered && io.MouseWheel != 0.0f) {
    // Zoom about the cursor: the UV under it stays put.
    const glm::vec2 before = screenToUv(mouse);
    uv_zoom_ = std::clamp(uv_zoom_ * std::exp(io.MouseWheel * 0.15f), 20.0f, 200000.0f);
    uv_centre_ += before - screenToUv(mouse);
  }
  const bool pan = active && (ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
                              (io.KeyAlt && ImGui::IsMouseDown(ImGuiMouseButton_Left)));
  if (pan) uv_centre_ -= glm::vec2(io.MouseDelta.x, -io.MouseDelta.y) / uv_zoom_;
  markerDragInput(hovered, active, mouse);
  // The UV view paints unless the 3D view owns the open stroke or a marker is being dragged.
  if (views_.drag_marker < 0 && !(stroke_ && views_.stroke_pane >= 0)) {
    const bool down = active && !pan && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    if (down && !stroke_) views_.stroke_pane = -1;
    paintInput(down, screenToUv(mouse));
  }
  drawUvOverlays(hovered, mouse);
  ImGui::End();
}

void Studio::drawUvOverlays(bool hovered, const glm::vec2& mouse) {
  Document& doc = *document_;
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(ImVec2(uv_rect_.min.x, uv_rect_.min.y), ImVec2(uv_rect_.max.x, uv_rect_.max.y), true);
  if (mirror_) {
    const glm::vec2 top = uvToScreen({0.5f, 1.0f}), bottom = uvToScreen({0.5f, 0.0f});
    draw->AddLine(ImVec2(top.x, top.y), ImVec2(bottom.x, bottom.y), IM_COL32(255, 200, 80, 110), 1.0f);
  }
  const int grab = hovered && !stroke_ && views_.drag_marker < 0 && display_.show_markers ? markerAt(mouse) : -1;
  if (views_.drag_marker >= 0 || (grab >= 0 && (display_.drag_markers || io.KeyShift) && !io.KeyAlt)) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  } else if ((hovered || stroke_) && !(stroke_ && views_.stroke_pane >= 0)) {
    const float radius = brush_.radius * uv_zoom_;
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius, IM_COL32(255, 255, 255, 200), 48, 1.5f);
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius * brush_.hardness, IM_COL32(255, 255, 255, 70), 48, 1.0f);
    if (mirror_) {
      const glm::vec2 uv = screenToUv(mouse);
      const glm::vec2 m = uvToScreen({1.0f - uv.x, uv.y});
      draw->AddCircle(ImVec2(m.x, m.y), radius, IM_COL32(255, 200, 80, 160), 48, 1.0f);
    }
  }
  // The tooltip: the marker under the cursor (its UV and every m_k(q)), or else the cell under it.
  const int region = std::clamp(brush_.region, 0, doc.regionCount() - 1);
  views_.cell_hover = CellHover{};
  views_.cell_hover.region = region;
  const int shown = views_.drag_marker >= 0 ? views_.drag_marker : grab;
  int cell = -1;
  if (hovered && !stroke_ && shown < 0 && display_.marker_cells && doc.markers_complete && !doc.cells.label.empty()) {
    const glm::vec2 uv = screenToUv(mouse);
    const int x = static_cast<int>(std::floor(uv.x * doc.cells.width));
    const int y = static_cast<int>(std::floor((1.0f - uv.y) * doc.cells.height));
    if (x >= 0 && x < doc.cells.width && y >= 0 && y < doc.cells.height) cell = doc.cells.at(x, y);
  }
  const int marker = shown >= 0 ? shown : cell;
  if (marker >= 0 && marker < doc.marker_weights.rows()) {
    if (cell >= 0) views_.cell_hover = {cell, region, doc.marker_weights(cell, region)};
    ImGui::BeginTooltip();
    ImGui::Text("%s%s  uv (%.3f, %.3f)", cell >= 0 ? "cell of " : "", doc.project.face_markers[marker].c_str(),
                doc.marker_uv(marker, 0), doc.marker_uv(marker, 1));
    for (int k = 0; k < doc.marker_weights.cols(); ++k) {
      const ImVec4 colour = k == region ? ImVec4(1.0f, 0.85f, 0.4f, 1.0f) : ImVec4(0.8f, 0.82f, 0.86f, 1.0f);
      ImGui::TextColored(colour, "  m[%s] = %.3f", doc.masks.region_names[k].c_str(), doc.marker_weights(marker, k));
    }
    if (display_.residual_heat && marker < views_.residuals.size() && !std::isnan(views_.residuals[marker]))
      ImGui::Text("  residual %.2f mm at frame %d", views_.residuals[marker], clock_.frame());
    if (shown >= 0)
      ImGui::TextDisabled(display_.drag_markers ? "drag to move the marker's UV"
                                                : "Shift+drag to move the marker's UV");
    ImGui::EndTooltip();
  }
  // Legend for the heat: the colour ramp from 0 to the full-heat residual.
  if (display_.residual_heat) {
    const float s = options_.ui_scale, w = 150.0f * s, h = 10.0f * s;
    const ImVec2 at(uv_rect_.min.x + 10.0f * s, uv_rect_.max.y - 30.0f * s);
    const int steps = 16;
    for (int i = 0; i < steps; ++i) {
      const float t0 = static_cast<float>(i) / steps, t1 = static_cast<float>(i + 1) / steps;
      draw->AddRectFilledMultiColor(
          ImVec2(at.x + t0 * w, at.y), ImVec2(at.x + t1 * w, at.y + h), toU32(heatColour(t0 * views_.heat_scale)),
          toU32(heatColour(t1 * views_.heat_scale)), toU32(heatColour(t1 * views_.heat_scale)),
          toU32(heatColour(t0 * views_.heat_scale)));
    }
    char text[128];
    if (views_.residuals.size() == 0)
      std::snprintf(text, sizeof text, "fit |Sw - t|  0 .. %.2f mm  (no solve yet)", views_.heat_scale);
    else if (std::isnan(views_.frame_fit))
      std::snprintf(text, sizeof text, "fit |Sw - t|  0 .. %.2f mm  (no region weights a marker)", views_.heat_scale);
    else // the frame's fit over the regions that weight a marker, as the timeline's take fit counts it
      std::snprintf(text, sizeof text, "fit |Sw - t|  0 .. %.2f mm   frame fit %.2f mm", views_.heat_scale,
                    views_.frame_fit);
    overlayText(draw, ImVec2(at.x, at.y + h + 2.0f * s), IM_COL32(210, 214, 222, 255), text);
  }
  draw->PopClipRect();
}

// [SECTION] Display settings of these views (drawn in the sidebar's Display section)

void Studio::drawViewSettings() {
  ImGui::Checkbox("Marker cells", &display_.marker_cells);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The markers' UV Voronoi cells, coloured by m_k(q) of the brush region; hover for the values");
  ImGui::SameLine();
  ImGui::Checkbox("Residual heat", &display_.residual_heat);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Marker dots coloured by how well the current frame fits them (mm)");
  if (display_.residual_heat) {
    ImGui::SetNextItemWidth(120.0f * options_.ui_scale);
    ImGui::SliderFloat("Heat max", &display_.heat_max_mm, 0.0f, 10.0f,
                       display_.heat_max_mm > 0.0f ? "%.2f mm" : "auto");
  }
  ImGui::Checkbox("Global | localized", &display_.side_by_side);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Split the 3D view: the global solve (one region) left, the localized solve right");
  ImGui::SameLine();
  ImGui::Checkbox("Move markers", &display_.drag_markers);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Click-drag a marker dot in the UV view to move its UV (Shift+drag does it with this off; "
                      "off, strokes paint over the markers)");
}

// [SECTION] Strokes

void Studio::paintInput(bool down, const std::optional<glm::vec2>& uv) {
  Document& doc = *document_;
  if (!down) {
    if (stroke_) endStroke(false);
    return;
  }
  if (!stroke_) {
    if (stroke_cancelled_) return;  // Esc cancelled the stroke this button press belongs to
    if (regionSuggestion()) return; // the views preview suggested masks: paint after Accept or Cancel
    doc.painter->setMirror(mirror_, 0.5f);
    stroke_.emplace(*doc.painter, &doc.undo, brush_);
    if (!stroke_->status()) {
      setError(stroke_->status().text());
      stroke_.reset();
      return;
    }
    stroke_time_ = 0.0;
    views_.live_weights_valid = false;
    // Painting a region whose file could not be read makes it the user's: the next save writes it.
    if (brush_.mode != engine::BrushMode::kSmooth && brush_.region < doc.regionCount())
      std::erase(doc.unreadable_masks, doc.masks.region_names[brush_.region]);
  }
  stroke_time_ += ImGui::GetIO().DeltaTime;
  if (!uv) return; // off the head or on a face without the paintable layout: no dab
  engine::StrokeSample sample;
  sample.uv = Eigen::Vector2f(uv->x, uv->y);
  sample.time = stroke_time_;
  const engine::Status status = stroke_->addSamples({&sample, 1});
  if (!status) setError(status.text());
}

void Studio::endStroke(bool cancel) {
  if (!stroke_) return;
  if (cancel)
    stroke_->cancelStroke();
  else
    stroke_->endStroke();
  stroke_.reset();
  views_.stroke_pane = -1;
  views_.live_weights_valid = false;
}

} // namespace studio
