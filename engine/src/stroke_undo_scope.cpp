#include "engine/paint/stroke_undo_scope.h"

#include <cassert>
#include <utility>

namespace engine {

StrokeUndoScope::StrokeUndoScope(MaskPainter& painter, MaskUndoStack* undo, const Brush& brush)
    : painter_(painter), undo_(undo) {
  assert(!painter.inStroke() && "another StrokeUndoScope is open on this painter");
  status_ = painter_.beginStroke(brush);
  active_ = status_.ok();
}

StrokeUndoScope::~StrokeUndoScope() {
  // Leaving scope without endStroke() (early return, error path) must not leave half a stroke in the mask.
  if (active_) cancelStroke();
}

Status StrokeUndoScope::addSamples(std::span<const StrokeSample> samples) {
  if (!active_) return status_.ok() ? Status::failure("", "addSamples after the stroke ended") : status_;
  Status status = painter_.addSamples(samples);
  if (status) samples_.insert(samples_.end(), samples.begin(), samples.end());
  return status;
}

bool StrokeUndoScope::endStroke() {
  if (!active_) return false;
  active_ = false;
  std::unique_ptr<MaskTileCommand> command = painter_.endStroke();
  if (!command || !undo_) return false;
  undo_->pushCommand(std::move(command));
  return true;
}

void StrokeUndoScope::cancelStroke() {
  if (!active_) return;
  active_ = false;
  painter_.cancelStroke();
}

} // namespace engine
