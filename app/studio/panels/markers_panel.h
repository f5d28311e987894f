#pragma once
// The sidebar's Markers section: how many face markers have a UV, Place markers (a background job) and its result.
#include <string>

#include "document.h"
#include "panels/panel_widgets.h"
#include "panels/studio_actions.h"

namespace studio {

struct MarkersPanelContext {
  const Document& document;
  JobProgress placement = {};
  const std::string& placement_summary; // the last placement's result ("" before one)
  StudioActions& actions;
};

void drawMarkersPanel(MarkersPanelContext& context);

} // namespace studio
