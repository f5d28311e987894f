#include "tools/camera_tool.h"

#include <imgui.h>

namespace studio {

bool CameraTool::viewportInput(OrbitCamera& camera, bool hovered, bool active, float view_height) {
  const ImGuiIO& io = ImGui::GetIO();
  if (hovered && io.MouseWheel != 0.0f) camera.zoom(io.MouseWheel);
  if (!active) {
    orbiting_ = false;
    return false;
  }
  const ImVec2 d = io.MouseDelta;
  const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && io.KeyAlt) orbiting_ = true;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    camera.pan(d.x, d.y, view_height);
  } else if (io.KeyAlt && ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
    camera.zoom((d.x + d.y) * 0.02f);
  } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right) || (left && orbiting_)) {
    camera.orbit(d.x, d.y);
  } else {
    return false;
  }
  return true;
}

bool CameraTool::uvViewInput(UvViewCamera& camera, bool hovered, bool active, const glm::vec2& mouse) {
  const ImGuiIO& io = ImGui::GetIO();
  // Zoom about the cursor: the UV under it stays put.
  if (hovered && io.MouseWheel != 0.0f) camera.zoomAbout(mouse, io.MouseWheel);
  const bool pan = active && (ImGui::IsMouseDown(ImGuiMouseButton_Middle) ||
                              (io.KeyAlt && ImGui::IsMouseDown(ImGuiMouseButton_Left)));
  if (pan) camera.pan(glm::vec2(io.MouseDelta.x, io.MouseDelta.y));
  return pan;
}

} // namespace studio
