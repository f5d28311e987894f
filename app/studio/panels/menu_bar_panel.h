#pragma once
// The main menu bar: File (open, recent, save, export, quit), Edit (undo and redo, naming the step), View (what the
// views show, the shortcuts), and the open project's name on the right.
#include "display_settings.h"
#include "document.h"
#include "panels/studio_actions.h"
#include "recent_projects.h"

namespace studio {

struct MenuBarPanelContext {
  const Document* document = nullptr; // the open project, null without one
  bool stroke_open = false;           // undo and redo wait for the stroke's end
  const RecentProjects& recent;
  bool can_export = false; // a solved take and no export running
  DisplaySettings& display;
  bool& show_help;
  float ui_scale = 1.0f;
  StudioActions& actions;
};

void drawMenuBarPanel(MenuBarPanelContext& context);

} // namespace studio
