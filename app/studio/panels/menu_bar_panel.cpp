#include "panels/menu_bar_panel.h"

#include <filesystem>
#include <imgui.h>
#include <string>
#include <system_error>

namespace studio {
namespace {

void drawFileMenu(MenuBarPanelContext& context) {
  StudioActions& actions = context.actions;
  const bool open = context.document != nullptr;
  if (ImGui::MenuItem("Open...", "Ctrl+O")) actions.showOpenDialog();
  if (ImGui::BeginMenu("Open Recent", !context.recent.entries().empty())) {
    // Missing files stay listed (a disconnected drive may come back) but cannot be chosen.
    for (const std::filesystem::path& entry : context.recent.entries()) {
      std::error_code ec;
      const bool exists = std::filesystem::is_regular_file(entry, ec);
      const std::string label = entry.filename().string() + "  " + entry.parent_path().string() +
                                (exists ? "" : "  (missing)") + "##" + entry.string();
      if (ImGui::MenuItem(label.c_str(), nullptr, false, exists)) actions.requestOpen(entry);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Remove missing")) actions.removeMissingRecent();
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S", false, open)) actions.save();
  if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S", false, open)) actions.showSaveAsDialog();
  ImGui::Separator();
  if (ImGui::MenuItem("Export...", nullptr, false, context.can_export)) actions.showExportDialog();
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) actions.requestQuit();
}

void drawEditMenu(MenuBarPanelContext& context) {
  const Document* doc = context.document;
  const bool can_undo = doc && doc->undo.canUndo() && !context.stroke_open;
  const bool can_redo = doc && doc->undo.canRedo() && !context.stroke_open;
  // The step's name, e.g. "Undo Accept suggested jawOpen" (the ## suffix keeps the item's id stable).
  const std::string undo = "Undo " + (can_undo ? doc->undo.undoLabel() : std::string()) + "##undo";
  const std::string redo = "Redo " + (can_redo ? doc->undo.redoLabel() : std::string()) + "##redo";
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, can_undo)) context.actions.undo();
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, can_redo)) context.actions.redo();
}

void drawViewMenu(MenuBarPanelContext& context) {
  DisplaySettings& display = context.display;
  ImGui::MenuItem("Wireframe", "W", &display.wireframe);
  ImGui::MenuItem("Markers", nullptr, &display.show_markers);
  ImGui::MenuItem("UV layout", nullptr, &display.uv_wireframe);
  if (ImGui::MenuItem("Fit UV view")) context.actions.fitUvView();
  ImGui::Separator();
  ImGui::MenuItem("Shortcuts", "F1", &context.show_help);
}

} // namespace

void drawMenuBarPanel(MenuBarPanelContext& context) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    drawFileMenu(context);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    drawEditMenu(context);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    drawViewMenu(context);
    ImGui::EndMenu();
  }
  // Document name and state on the right.
  if (const Document* doc = context.document) {
    const std::string name = doc->project.file.filename().string() + (doc->undo.isModified() ? " *" : "");
    const float width = ImGui::CalcTextSize(name.c_str()).x;
    ImGui::SameLine(ImGui::GetWindowWidth() - width - 16.0f * context.ui_scale);
    ImGui::TextDisabled("%s", name.c_str());
  }
  ImGui::EndMainMenuBar();
}

} // namespace studio
