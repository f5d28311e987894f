#pragma once
// PaintTool: turns the pointer into paint strokes of the document (engine::ProjectSession). The first frame the
// button is down opens a stroke (ProjectSession::beginStroke with the brush and mirror of that moment); each frame
// feeds it one engine::StrokeSample (the UV under the pointer, the stroke's time); releasing ends it as one undo
// step. Esc cancels the open stroke (the session rolls the masks back) and the button still held then paints nothing
// until it is released. The views hand it the UV under the pointer: the UV view maps the screen, the 3D view casts a
// ray. The session holds the stroke and its undo step; the tool holds what belongs to the pointer (the view the
// stroke began in, its clock, the block after Esc).
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>

#include "document.h"
#include "engine/core/status.h"
#include "engine/paint/brush.h"

namespace studio {

// One frame of the pointer over a view that paints.
struct PaintPointer {
  bool down = false;           // the left button is held and the view has the pointer
  std::optional<glm::vec2> uv; // the paintable-layout UV under it; nullopt: off the layout, no dab this frame
  int pane = -1;               // the view: -1 the UV view, 0 or 1 a pane of the 3D view
  double seconds = 0.0;        // the frame's time, >= 0 (the samples' clock)
};

class PaintTool {
public:
  // Feeds this frame's pointer: opens the stroke (button down, none open), feeds its sample, or ends it (button up).
  // @param[in,out] doc        the session the stroke is painted in; it must outlive the open stroke (end() or
  //                           cancel() before it goes)
  // @param[in]     brush      the brush a new stroke copies (its region must be one of the document's)
  // @param[in]     mirror     a new stroke paints mirrored across u = 0.5 too
  // @param[in]     can_start  false while no stroke may open (the views preview suggested masks)
  // @return ok, or why the stroke could not open or take the sample (no stroke is open after a failed open)
  engine::Status input(Document& doc, const engine::Brush& brush, bool mirror, bool can_start,
                       const PaintPointer& pointer);
  // Ends the open stroke: one undo step (nothing if it changed nothing).
  void end();
  // Esc: rolls the open stroke back; strokes resume once the button was released. @return false without a stroke
  bool cancel();
  // Call once a frame with the left button's state: a release lifts the block cancel() set.
  void trackButton(bool down);

  // A stroke of this tool is open in its session.
  bool stroking() const { return doc_ != nullptr && doc_->strokeOpen(); }
  // The view the open stroke began in (PaintPointer::pane); -1 without one.
  int pane() const { return stroking() ? pane_ : -1; }
  // Strokes opened so far.
  std::uint64_t strokes() const { return strokes_; }

private:
  Document* doc_ = nullptr; // the session of the open stroke, null when none is open
  int pane_ = -1;
  double time_ = 0.0;    // seconds since the stroke began
  bool blocked_ = false; // Esc cancelled the stroke the held button belongs to
  std::uint64_t strokes_ = 0;
};

} // namespace studio
