#pragma once
// The sidebar's Project section: the open project's file, what it holds (vertices, shapes, markers, masks, solve
// mode), and Save / Save As.
#include "document.h"
#include "panels/studio_actions.h"

namespace studio {

struct ProjectPanelContext {
  const Document& document;
  StudioActions& actions;
};

void drawProjectPanel(ProjectPanelContext& context);

} // namespace studio
