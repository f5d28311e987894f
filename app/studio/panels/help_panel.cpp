#include "panels/help_panel.h"

#include <imgui.h>

namespace studio {

void drawHelpPanel(HelpPanelContext& context) {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.94f);
  ImGui::Begin("Shortcuts (F1)", &context.open,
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

} // namespace studio
