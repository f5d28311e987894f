// [SECTION] File browser
// [SECTION] Unsaved changes
// [SECTION] Recovery
#include "panels/project_dialogs.h"

#include <imgui.h>
#include <optional>

namespace studio {
namespace {

// [SECTION] File browser

void drawBrowser(ProjectDialogsContext& context) {
  const std::optional<std::filesystem::path> chosen = context.browser.draw(context.ui_scale);
  if (!chosen) return;
  if (context.browser.mode() == FileBrowser::Mode::kOpen)
    context.actions.requestOpen(*chosen);
  else if (context.browser.mode() == FileBrowser::Mode::kExport)
    context.actions.exportTake(*chosen);
  else
    context.actions.saveAs(*chosen);
}

// [SECTION] Unsaved changes

void drawGuard(ProjectDialogsContext& context) {
  if (context.guard != GuardAction::kNone && context.guard_popup) {
    ImGui::OpenPopup("Unsaved changes");
    context.guard_popup = false;
  }
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const bool quitting = context.guard == GuardAction::kQuit;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f); // full paths can be long
  ImGui::TextUnformatted(context.actions.guardQuestion().c_str());
  ImGui::PopTextWrapPos();
  GuardChoice choice = GuardChoice::kCancel;
  bool answered = false;
  if (ImGui::Button(quitting ? "Save and quit" : "Save and open")) answered = true, choice = GuardChoice::kSave;
  ImGui::SameLine();
  if (ImGui::Button(quitting ? "Quit without saving" : "Discard changes"))
    answered = true, choice = GuardChoice::kDiscard;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || context.guard == GuardAction::kNone) answered = true, choice = GuardChoice::kCancel;
  if (answered) {
    context.actions.resolveGuard(choice);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// [SECTION] Recovery

void drawRecovery(ProjectDialogsContext& context) {
  if (context.recovery_offered && context.recovery_popup) {
    ImGui::OpenPopup("Recover unsaved masks");
    context.recovery_popup = false;
  }
  if (!ImGui::BeginPopupModal("Recover unsaved masks", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("Masks painted after the last save were autosaved and never saved:");
  ImGui::TextDisabled("%s", context.recovery_file.string().c_str());
  bool close = !context.recovery_offered;
  if (ImGui::Button("Recover unsaved masks")) {
    context.actions.recoverMasks();
    close = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    context.actions.discardRecovery();
    close = true;
  }
  if (close) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

} // namespace

void drawProjectDialogs(ProjectDialogsContext& context) {
  drawBrowser(context);
  if (!context.popups) return; // tests answer through resolveGuard / recoverMasks / discardRecovery
  drawGuard(context);
  drawRecovery(context);
}

} // namespace studio
