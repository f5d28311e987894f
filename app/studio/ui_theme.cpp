#include "ui_theme.h"

#include <filesystem>
#include <imgui.h>
#include <system_error>

namespace studio {

void applyTheme(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.ScrollbarRounding = 3.0f;
  style.TabRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.FrameBorderSize = 0.0f;
  style.WindowPadding = ImVec2(10, 8);
  style.FramePadding = ImVec2(6, 4);
  style.ItemSpacing = ImVec2(8, 6);
  style.IndentSpacing = 14.0f;
  ImVec4* c = style.Colors;
  c[ImGuiCol_Text] = ImVec4(0.88f, 0.89f, 0.91f, 1.0f);
  c[ImGuiCol_TextDisabled] = ImVec4(0.52f, 0.54f, 0.58f, 1.0f);
  c[ImGuiCol_WindowBg] = ImVec4(0.115f, 0.12f, 0.13f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.10f, 0.105f, 0.115f, 1.0f);
  c[ImGuiCol_PopupBg] = ImVec4(0.10f, 0.105f, 0.115f, 0.98f);
  c[ImGuiCol_Border] = ImVec4(0.05f, 0.05f, 0.06f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.18f, 0.19f, 0.21f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.23f, 0.25f, 0.28f, 1.0f);
  c[ImGuiCol_FrameBgActive] = ImVec4(0.26f, 0.29f, 0.33f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.085f, 0.09f, 0.10f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.085f, 0.09f, 0.10f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.085f, 0.09f, 0.10f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.22f, 0.25f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.25f, 0.30f, 0.38f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.26f, 0.42f, 0.62f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.21f, 0.23f, 0.26f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.27f, 0.33f, 0.42f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.24f, 0.45f, 0.72f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(0.45f, 0.70f, 1.0f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.38f, 0.60f, 0.92f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(0.50f, 0.72f, 1.0f, 1.0f);
  c[ImGuiCol_Separator] = ImVec4(0.20f, 0.21f, 0.24f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.30f, 0.58f, 0.95f, 1.0f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1.0f, 1.0f, 1.0f, 0.03f);
  style.ScaleAllSizes(scale);
}

void loadFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"};
  std::error_code ec;
  for (const char* path : candidates) {
    if (std::filesystem::exists(path, ec) && io.Fonts->AddFontFromFileTTF(path, 15.0f * scale) != nullptr) return;
  }
  ImFontConfig config;
  config.SizePixels = 13.0f * scale;
  io.Fonts->AddFontDefault(&config);
}

} // namespace studio
