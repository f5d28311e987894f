#pragma once
// StrokeUndoScope: the one way to paint a stroke. Constructing it begins the stroke; endStroke() commits it as one
// undo step; cancelStroke() or destroying the scope without endStroke() rolls the mask back exactly. So begin and
// end cannot be unbalanced (Blender warns that a missing ED_image_undo_push_end leaves the undo system invalid).
//
// The studio keeps an open stroke across frames in a std::optional:
//   stroke_.emplace(painter, &undo, brush);            // pointer down
//   stroke_->addSamples(frame_samples);                // every frame while down
//   stroke_->endStroke(); stroke_.reset();             // pointer up (Esc: cancelStroke())
#include <span>
#include <vector>

#include "engine/core/status.h"
#include "engine/paint/brush.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/stroke_sample.h"

namespace engine {

class StrokeUndoScope {
public:
  // Begins a stroke (beginStroke). Check status(): if the brush does not fit the mask no stroke is open and the
  // other calls do nothing.
  // @param[in] painter  must have no open stroke (one scope per painter at a time); must outlive the scope
  // @param[in] undo     stack that receives the step at endStroke(), or null to paint without undo; must outlive
  //                     the scope
  // @param[in] brush    the stroke's brush (copied: later edits to it do not affect this stroke)
  StrokeUndoScope(MaskPainter& painter, MaskUndoStack* undo, const Brush& brush);
  // Rolls back if the stroke is still open.
  ~StrokeUndoScope();
  StrokeUndoScope(const StrokeUndoScope&) = delete;
  StrokeUndoScope& operator=(const StrokeUndoScope&) = delete;

  // Result of beginning the stroke.
  const Status& status() const { return status_; }
  // True from a successful begin until endStroke() or cancelStroke().
  bool active() const { return active_; }

  // Paints samples (in order, continuing the path from the previous call) and records them.
  // @param[in] samples  uv finite, pressure in [0, 1], radius in [0, 1] (0 = brush radius)
  // @return ok; the begin failure if no stroke is open; or a failure naming the first bad sample, in which case
  //         none of `samples` is painted or recorded and the stroke stays open
  Status addSamples(std::span<const StrokeSample> samples);
  // Commits: pushes one MaskTileCommand holding the before-state of the changed tiles. A stroke that changed
  // nothing pushes nothing.
  // @return true if an undo step was pushed
  bool endStroke();
  // Rolls every texel the stroke touched back to its before-stroke value; pushes nothing.
  void cancelStroke();

  // Every sample added so far: replaying them with the same brush and mirror settings reproduces the stroke.
  const std::vector<StrokeSample>& samples() const { return samples_; }

private:
  MaskPainter& painter_;
  MaskUndoStack* undo_;
  Status status_;
  bool active_ = false;
  std::vector<StrokeSample> samples_;
};

} // namespace engine
