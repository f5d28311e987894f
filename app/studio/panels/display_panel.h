#pragma once
// The sidebar's Display section: the mask overlay's opacity, wireframes, marker dots, the cell view, residual heat,
// the side-by-side comparison and the marker tool's switch.
#include "display_settings.h"

namespace studio {

struct DisplayPanelContext {
  DisplaySettings& display;
  float ui_scale = 1.0f;
};

void drawDisplayPanel(DisplayPanelContext& context);

} // namespace studio
