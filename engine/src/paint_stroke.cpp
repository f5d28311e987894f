#include "engine/paint/paint_stroke.h"

#include "engine/paint/stroke_undo_scope.h"

namespace engine {

Status paintStroke(MaskPainter& painter, MaskUndoStack* undo, const Brush& brush,
                   std::span<const StrokeSample> samples) {
  StrokeUndoScope stroke(painter, undo, brush);
  if (!stroke.status()) return stroke.status();
  // On a bad sample the scope's destructor rolls back, so a failed replay changes nothing.
  if (Status status = stroke.addSamples(samples); !status) return status;
  stroke.endStroke();
  return Status::success();
}

} // namespace engine
