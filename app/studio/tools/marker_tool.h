#pragma once
// MarkerTool: moves a face marker's UV by dragging its dot in the UV view. A click on a dot grabs it when the tool is
// on (DisplaySettings::drag_markers) or Shift is held - never with Alt, during a stroke or with the dots hidden; the
// marker follows the pointer over the paintable layout; the release is one undo step ("Move <marker>"). The move
// itself is the session's (ProjectSession::beginMarkerMove -> dragMarker -> endMarkerMove); the tool holds what
// belongs to the pointer (the grab offset, the selection).
#include <cstdint>
#include <glm/glm.hpp>

#include "document.h"
#include "uv_view_camera.h"

namespace studio {

// When the tool may grab a marker.
struct MarkerToolSettings {
  bool enabled = false;      // DisplaySettings::drag_markers: a plain drag grabs (else Shift+drag)
  bool markers_shown = true; // DisplaySettings::show_markers
  float ui_scale = 1.0f;     // the grab distance scales with it
};

class MarkerTool {
public:
  // This frame's pointer over the UV view (reads ImGui's mouse and modifier state).
  // @param[in,out] doc       the session whose marker moves (its move stays open while the button is held)
  // @param[in]     hovered, active  the view's canvas item is hovered / has the pointer
  // @param[in]     stroking  a stroke is open: no grab
  void input(Document& doc, const UvViewCamera& view, const MarkerToolSettings& settings, bool hovered, bool active,
             const glm::vec2& mouse, bool stroking);
  // The marker held (-1 when none): the UV view does not paint then.
  int dragged() const { return dragged_; }
  // The last marker grabbed (its dot is highlighted), -1 before one.
  int selected() const { return selected_; }
  // Bumped at each grab, move and release: the marker dots follow a move the session has not made a step yet (its
  // revisions().markers moves with the release, an undo or a redo).
  std::uint64_t revision() const { return revision_; }
  // Drops the drag and the selection (another document: the old session took its open move with it).
  void reset();

  // The marker whose dot is nearest to `screen` within the grab distance (7 px, scaled), -1 if none.
  static int markerAt(const Document& doc, const UvViewCamera& view, const glm::vec2& screen, float ui_scale);

private:
  int dragged_ = -1, selected_ = -1;
  glm::vec2 offset_{0.0f}; // the marker's UV minus the UV under the pointer at the grab
  std::uint64_t revision_ = 0;
};

} // namespace studio
