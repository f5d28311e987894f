// Studio views: the 3D viewport and the UV view (images of the renderer's offscreen framebuffers) and the mouse
// input they receive - camera moves, and paint strokes turned into engine::StrokeSamples.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <imgui.h>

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

} // namespace

void Studio::drawViewport(const ScreenRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.min.x, rect.min.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(rect.size().x, rect.size().y), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr, kViewFlags | ImGuiWindowFlags_NoTitleBar);
  ImGui::PopStyleVar();
  viewport_rect_ = canvas("##viewport", document_ ? viewport_texture_ : 0);
  const ImGuiIO& io = ImGui::GetIO();
  if (document_) {
    if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
    if (ImGui::IsItemActive()) {
      const ImVec2 d = io.MouseDelta;
      if (ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
        camera_.pan(d.x, d.y, viewport_rect_.size().y);
      } else if (io.KeyAlt && ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        camera_.zoom((d.x + d.y) * 0.02f);
      } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left) || ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
        // Alt+LMB orbits like Maya; plain LMB/RMB drag orbits too (painting happens in the UV view).
        camera_.orbit(d.x, d.y);
      }
    }
  }
  // Overlays: the view's name, the frame, the error banner.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float pad = 8.0f * options_.ui_scale;
  const ImVec2 corner(viewport_rect_.min.x + pad, viewport_rect_.min.y + pad);
  if (document_) {
    char text[160];
    std::snprintf(text, sizeof text, "Perspective  |  localized blend (GPU)  |  frame %d", clock_.frame());
    overlayText(draw, corner, IM_COL32(200, 205, 215, 255), text);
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
  ImGui::End();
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
  paintInput(active && !pan && ImGui::IsMouseDown(ImGuiMouseButton_Left), mouse);

  // Overlays: brush circle (and its mirror), the mirror axis, the marker under the cursor.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(ImVec2(uv_rect_.min.x, uv_rect_.min.y), ImVec2(uv_rect_.max.x, uv_rect_.max.y), true);
  if (mirror_) {
    const glm::vec2 top = uvToScreen({0.5f, 1.0f}), bottom = uvToScreen({0.5f, 0.0f});
    draw->AddLine(ImVec2(top.x, top.y), ImVec2(bottom.x, bottom.y), IM_COL32(255, 200, 80, 110), 1.0f);
  }
  if (hovered || stroke_) {
    const float radius = brush_.radius * uv_zoom_;
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius, IM_COL32(255, 255, 255, 200), 48, 1.5f);
    draw->AddCircle(ImVec2(mouse.x, mouse.y), radius * brush_.hardness, IM_COL32(255, 255, 255, 70), 48, 1.0f);
    if (mirror_) {
      const glm::vec2 uv = screenToUv(mouse);
      const glm::vec2 m = uvToScreen({1.0f - uv.x, uv.y});
      draw->AddCircle(ImVec2(m.x, m.y), radius, IM_COL32(255, 200, 80, 160), 48, 1.0f);
    }
  }
  if (hovered && !stroke_ && display_.show_markers) {
    // Hover a marker: its name and m_k(q), what the localized solve weighs it by.
    int nearest = -1;
    float best = 8.0f * options_.ui_scale;
    for (int q = 0; q < static_cast<int>(doc.marker_points.size()); ++q) {
      if (doc.marker_points[q].face < 0) continue;
      const glm::vec2 p = uvToScreen({doc.marker_uv(q, 0), doc.marker_uv(q, 1)});
      const float d = glm::length(p - mouse);
      if (d < best) best = d, nearest = q;
    }
    if (nearest >= 0) {
      ImGui::BeginTooltip();
      ImGui::Text("%s  uv (%.3f, %.3f)", doc.project.face_markers[nearest].c_str(), doc.marker_uv(nearest, 0),
                  doc.marker_uv(nearest, 1));
      for (int k = 0; k < doc.marker_weights.cols(); ++k)
        ImGui::Text("  m[%s] = %.3f", doc.masks.region_names[k].c_str(), doc.marker_weights(nearest, k));
      ImGui::EndTooltip();
    }
  }
  draw->PopClipRect();
  ImGui::End();
}

void Studio::paintInput(bool down, const glm::vec2& mouse) {
  Document& doc = *document_;
  if (!down) {
    if (stroke_) endStroke(false);
    return;
  }
  if (!stroke_) {
    doc.painter->setMirror(mirror_, 0.5f);
    stroke_.emplace(*doc.painter, &doc.undo, brush_);
    if (!stroke_->status()) {
      setError(stroke_->status().text());
      stroke_.reset();
      return;
    }
    stroke_time_ = 0.0;
  }
  const glm::vec2 uv = screenToUv(mouse);
  engine::StrokeSample sample;
  sample.uv = Eigen::Vector2f(uv.x, uv.y);
  sample.time = stroke_time_;
  stroke_time_ += ImGui::GetIO().DeltaTime;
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
}

} // namespace studio
