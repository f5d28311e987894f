#pragma once
// CameraTool: the pointer's camera moves in both views. In the 3D view (Maya's keys): the wheel zooms, Alt+LMB and
// RMB drags orbit, MMB drags pan, Alt+RMB drags zoom; a drag that began as a camera move stays one. In the UV view:
// the wheel zooms about the cursor, MMB and Alt+LMB drags pan. The views call it before painting: what the camera
// took does not paint.
#include <glm/glm.hpp>

#include "orbit_camera.h"
#include "uv_view_camera.h"

namespace studio {

class CameraTool {
public:
  // This frame's pointer over the 3D view (reads ImGui's mouse state).
  // @param[in] hovered, active  the view's canvas item is hovered / has the pointer
  // @param[in] view_height      the view's height in pixels (the pan's scale)
  // @return true when the pointer moved the camera this frame
  bool viewportInput(OrbitCamera& camera, bool hovered, bool active, float view_height);
  // This frame's pointer over the UV view. @return true while it pans (the drag does not paint)
  bool uvViewInput(UvViewCamera& camera, bool hovered, bool active, const glm::vec2& mouse);

  // An Alt+LMB orbit is under way (it goes on without Alt until the button is released).
  bool orbiting() const { return orbiting_; }
  void reset() { orbiting_ = false; }

private:
  bool orbiting_ = false;
};

} // namespace studio
