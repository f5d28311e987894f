#pragma once
// UvViewCamera: the UV view's 2D camera - the UV at the view's centre and the zoom - and the mapping between UVs
// (u right, v up) and the screen pixels of the view's rectangle.
#include <glm/glm.hpp>

#include "screen_rect.h"

namespace studio {

struct UvViewCamera {
  ScreenRect rect;              // where the view was drawn in the last frame
  glm::vec2 centre{0.5f, 0.5f}; // the UV at the rectangle's centre
  float zoom = 0.0f;            // pixels per UV unit; 0 = fit at the next frame

  glm::vec2 uvToScreen(const glm::vec2& uv) const;
  glm::vec2 screenToUv(const glm::vec2& screen) const;
  // Fits the unit UV square into the rectangle (zoom 0 while the rectangle is not known).
  void fit();
  // Zooms about a screen point, which keeps its UV. @param[in] steps  wheel notches (positive = closer)
  void zoomAbout(const glm::vec2& screen, float steps);
  // Moves the view with a drag. @param[in] pixels  the pointer's move (right, down)
  void pan(const glm::vec2& pixels);
};

} // namespace studio
