#include "panels/brush_panel.h"

#include <imgui.h>

namespace studio {

const char* brushModeName(engine::BrushMode mode) {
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

void drawBrushPanel(BrushPanelContext& context) {
  engine::Brush& brush = context.brush;
  const engine::BrushMode modes[] = {engine::BrushMode::kPaint, engine::BrushMode::kErase, engine::BrushMode::kSmooth,
                                     engine::BrushMode::kFill};
  for (int m = 0; m < 4; ++m) {
    if (m > 0) ImGui::SameLine();
    const bool on = brush.mode == modes[m];
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(brushModeName(modes[m]))) brush.mode = modes[m];
    if (on) ImGui::PopStyleColor();
  }
  ImGui::SliderFloat("Radius", &brush.radius, 0.002f, 0.25f, "%.3f UV", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("Strength", &brush.strength, 0.0f, 1.0f, "%.2f");
  ImGui::SliderFloat("Hardness", &brush.hardness, 0.0f, 1.0f, "%.2f");
  if (brush.mode == engine::BrushMode::kFill)
    ImGui::SliderFloat("Tolerance", &brush.fill_tolerance, 0.0f, 1.0f, "%.2f");
  ImGui::Checkbox("Mirror (X)", &context.mirror);
  if (const engine::MaskUndoStack* undo = context.undo)
    ImGui::TextDisabled("undo %d / redo %d  (%.1f MB)", undo->undoCount(), undo->redoCount(),
                        static_cast<double>(undo->bytes()) / (1024.0 * 1024.0));
}

} // namespace studio
