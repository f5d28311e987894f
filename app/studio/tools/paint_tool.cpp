#include "tools/paint_tool.h"

#include <algorithm>

namespace studio {

engine::Status PaintTool::input(Document& doc, const engine::Brush& brush, bool mirror, bool can_start,
                                const PaintPointer& pointer) {
  if (!pointer.down) {
    end();
    return {};
  }
  if (!stroke_) {
    if (blocked_ || !can_start) return {};
    doc.painter->setMirror(mirror, 0.5f);
    stroke_.emplace(*doc.painter, &doc.undo, brush);
    if (const engine::Status status = stroke_->status(); !status) {
      stroke_.reset();
      return status;
    }
    pane_ = pointer.pane;
    time_ = 0.0;
    ++strokes_;
    // Painting a region whose file could not be read makes it the user's: the next save writes it.
    if (brush.mode != engine::BrushMode::kSmooth && brush.region < doc.regionCount())
      std::erase(doc.unreadable_masks, doc.masks.region_names[brush.region]);
  }
  time_ += pointer.seconds;
  if (!pointer.uv) return {}; // off the head or on a face without the paintable layout: no dab
  engine::StrokeSample sample;
  sample.uv = Eigen::Vector2f(pointer.uv->x, pointer.uv->y);
  sample.time = time_;
  return stroke_->addSamples({&sample, 1});
}

void PaintTool::end() {
  if (!stroke_) return;
  stroke_->endStroke();
  stroke_.reset();
}

bool PaintTool::cancel() {
  if (!stroke_) return false;
  stroke_->cancelStroke();
  stroke_.reset();
  blocked_ = true;
  return true;
}

void PaintTool::trackButton(bool down) {
  if (!down) blocked_ = false;
}

} // namespace studio
