#include "tools/paint_tool.h"

namespace studio {

engine::Status PaintTool::input(Document& doc, const engine::Brush& brush, bool mirror, bool can_start,
                                const PaintPointer& pointer) {
  if (!pointer.down) {
    end();
    return {};
  }
  if (!stroking()) {
    if (blocked_ || !can_start) return {};
    // (the session makes a painted region whose file could not be read the user's when the stroke ends)
    if (const engine::Status status = doc.beginStroke(brush, mirror); !status) return status;
    doc_ = &doc;
    pane_ = pointer.pane;
    time_ = 0.0;
    ++strokes_;
  }
  time_ += pointer.seconds;
  if (!pointer.uv) return {}; // off the head or on a face without the paintable layout: no dab
  engine::StrokeSample sample;
  sample.uv = Eigen::Vector2f(pointer.uv->x, pointer.uv->y);
  sample.time = time_;
  return doc_->feedStroke({&sample, 1});
}

void PaintTool::end() {
  if (stroking()) doc_->endStroke();
  doc_ = nullptr;
}

bool PaintTool::cancel() {
  if (!stroking()) {
    doc_ = nullptr;
    return false;
  }
  doc_->cancelStroke();
  doc_ = nullptr;
  blocked_ = true;
  return true;
}

void PaintTool::trackButton(bool down) {
  if (!down) blocked_ = false;
}

} // namespace studio
