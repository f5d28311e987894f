#pragma once
// The sidebar's Brush section: the mode (paint, erase, smooth, fill), radius, strength, hardness, the fill's
// tolerance, mirror, and what the undo stack holds.
#include "engine/paint/brush.h"
#include "engine/paint/mask_undo_stack.h"

namespace studio {

struct BrushPanelContext {
  engine::Brush& brush;
  bool& mirror;                                // strokes mirrored across u = 0.5
  const engine::MaskUndoStack* undo = nullptr; // the open project's, null without one
};

void drawBrushPanel(BrushPanelContext& context);

// "Paint", "Erase", "Smooth" or "Fill".
const char* brushModeName(engine::BrushMode mode);

} // namespace studio
