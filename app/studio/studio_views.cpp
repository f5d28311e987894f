// Studio views: the 3D viewport and the UV view (images of the renderer's offscreen framebuffers), which hand the
// mouse to the tools (tools/: CameraTool, then MarkerTool in the UV view, then PaintTool with the UV under the
// pointer - in the UV view from the screen, on the mesh through a ray cast), and their overlays (brush, cell tooltip,
// residual legend, pane labels).
//
// [SECTION] 3D viewport
// [SECTION] UV view
// [SECTION] Strokes
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

#include "engine/project/surface_uv.h"
#include "panels/panel_widgets.h"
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
  const int pane = paint_.pane() >= 0 ? paint_.pane() : viewportPaneAt(screen);
  if (pane < 0) return std::nullopt;
  // During a stroke the surface stays as it was at the stroke's start (the live re-solve moves the face under it).
  if (!paint_.stroking()) prepareRayCast(pane);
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
  // The camera first: what it takes does not paint.
  const bool camera = camera_tool_.viewportInput(camera_, hovered, active, viewport_rect_.size().y);
  const bool owns_stroke = paint_.pane() >= 0;
  const bool left = active && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  if (!camera && left && (owns_stroke || !paint_.stroking())) {
    // LMB on the head paints: the ray through the cursor gives the surface point, its triangle a UV.
    int pane = paint_.pane();
    if (!paint_.stroking()) {
      pane = viewportPaneAt(mouse);
      if (pane < 0) return;
      prepareRayCast(pane);
    }
    paintInput({true, viewportSurfaceUv(mouse), pane, io.DeltaTime});
    return;
  }
  if (owns_stroke && !left) paintInput({});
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
    if (ImGui::IsItemHovered() && !ImGui::GetIO().KeyAlt && !camera_tool_.orbiting()) {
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

void Studio::drawUvView(const ScreenRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.min.x, rect.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.size().x, rect.size().y), ImGuiCond_Always);
  ImGui::Begin("UV / Masks", nullptr, kViewFlags);
  if (!document_) {
    ImGui::TextDisabled("no project");
    uv_camera_.rect = {};
    ImGui::End();
    return;
  }
  Document& doc = *document_;
  if (ImGui::SmallButton("Fit")) fitUvView();
  ImGui::SameLine();
  ImGui::Checkbox("Cells", &display_.marker_cells);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Voronoi cells of the markers, coloured by m_k(q) of the brush region");
  ImGui::SameLine();
  if (ImGui::Checkbox("Heat", &display_.residual_heat)) views_.residuals_dirty = true;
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
  uv_camera_.rect = canvas("##uvview", uv_camera_.zoom > 0.0f ? uv_texture_ : 0);
  if (uv_camera_.zoom <= 0.0f) uv_camera_.fit();
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  // The camera, then the marker tool, then the brush.
  const bool pan = camera_tool_.uvViewInput(uv_camera_, hovered, active, mouse);
  marker_tool_.input(doc, uv_camera_, markerToolSettings(), hovered, active, mouse, paint_.stroking());
  // The UV view paints unless the 3D view owns the open stroke or a marker is being dragged.
  if (marker_tool_.dragged() < 0 && paint_.pane() < 0) {
    const bool down = active && !pan && ImGui::IsMouseDown(ImGuiMouseButton_Left);
    paintInput({down, uv_camera_.screenToUv(mouse), -1, io.DeltaTime});
  }
  drawUvOverlays(hovered, mouse);
  ImGui::End();
}

void Studio::drawUvOverlays(bool hovered, const glm::vec2& mouse) {
  Document& doc = *document_;
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(ImVec2(uv_camera_.rect.min.x, uv_camera_.rect.min.y),
                     ImVec2(uv_camera_.rect.max.x, uv_camera_.rect.max.y), true);
  if (mirror_) {
    const glm::vec2 top = uv_camera_.uvToScreen({0.5f, 1.0f}), bottom = uv_camera_.uvToScreen({0.5f, 0.0f});
    draw->AddLine(ImVec2(top.x, top.y), ImVec2(bottom.x, bottom.y), IM_COL32(255, 200, 80, 110), 1.0f);
  }
  const bool stroking = paint_.stroking();
  const int dragged = marker_tool_.dragged();
  const int grab = hovered && !stroking && dragged < 0 && display_.show_markers
                       ? MarkerTool::markerAt(doc, uv_camera_, mouse, options_.ui_scale)
                       : -1;
  if (dragged >= 0 || (grab >= 0 && (display_.drag_markers || io.KeyShift) && !io.KeyAlt)) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  } else if ((hovered || stroking) && paint_.pane() < 0) {
    const float radius = brush_.radius * uv_camera_.zoom;
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius, IM_COL32(255, 255, 255, 200), 48, 1.5f);
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius * brush_.hardness, IM_COL32(255, 255, 255, 70), 48, 1.0f);
    if (mirror_) {
      const glm::vec2 uv = uv_camera_.screenToUv(mouse);
      const glm::vec2 m = uv_camera_.uvToScreen({1.0f - uv.x, uv.y});
      draw->AddCircle(ImVec2(m.x, m.y), radius, IM_COL32(255, 200, 80, 160), 48, 1.0f);
    }
  }
  // The tooltip: the marker under the cursor (its UV and every m_k(q)), or else the cell under it.
  const int region = std::clamp(brush_.region, 0, doc.regionCount() - 1);
  views_.cell_hover = CellHover{};
  views_.cell_hover.region = region;
  const int shown = dragged >= 0 ? dragged : grab;
  int cell = -1;
  if (hovered && !stroking && shown < 0 && display_.marker_cells && doc.markers_complete && !doc.cells.label.empty()) {
    const glm::vec2 uv = uv_camera_.screenToUv(mouse);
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
    const ImVec2 at(uv_camera_.rect.min.x + 10.0f * s, uv_camera_.rect.max.y - 30.0f * s);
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

// [SECTION] Strokes

void Studio::paintInput(const PaintPointer& pointer) {
  // While the views preview suggested masks no stroke opens: paint after Accept or Cancel.
  const engine::Status status = paint_.input(*document_, brush_, mirror_, regionSuggestion() == nullptr, pointer);
  if (!status) setError(status.text());
}

MarkerToolSettings Studio::markerToolSettings() const {
  return {display_.drag_markers, display_.show_markers, options_.ui_scale};
}

} // namespace studio
