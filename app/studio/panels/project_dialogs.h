#pragma once
// The project dialogs: the file browser (open, save as, export), the unsaved-changes guard and the offer to recover
// autosaved masks. With popups off (tests) only the browser draws; the tests answer the others through the API.
#include <filesystem>

#include "file_browser.h"
#include "panels/studio_actions.h"
#include "unsaved_changes_guard.h"

namespace studio {

struct ProjectDialogsContext {
  FileBrowser& browser;
  bool popups = true;                     // the modal guard and recovery offer are shown
  GuardAction guard = GuardAction::kNone; // what waits for the guard's answer
  bool& guard_popup;                      // open the guard's modal at this frame
  bool recovery_offered = false;          // a recovery file newer than the project was found
  bool& recovery_popup;                   // open the recovery modal at this frame
  const std::filesystem::path& recovery_file;
  float ui_scale = 1.0f;
  StudioActions& actions;
};

void drawProjectDialogs(ProjectDialogsContext& context);

} // namespace studio
