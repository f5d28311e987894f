#pragma once
// paintStroke: replays a recorded stroke (e.g. from a test or a script) as one undo step.
#include <span>

#include "engine/core/status.h"
#include "engine/paint/brush.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/stroke_sample.h"

namespace engine {

// Paints `samples` with `brush` in one stroke: begin, add all samples, end.
// @param[in,out] painter  paints its mask; must have no open stroke
// @param[in,out] undo     receives the stroke's undo step, or null
// @param[in]     brush    see Brush::validate()
// @param[in]     samples  the recorded stroke, in order
// @return ok, or the brush or sample failure; on failure the mask is left exactly as it was and nothing is pushed
Status paintStroke(MaskPainter& painter, MaskUndoStack* undo, const Brush& brush,
                   std::span<const StrokeSample> samples);

} // namespace engine
