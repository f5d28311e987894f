#pragma once
// ScreenRect: a rectangle of the screen in ImGui pixels (origin top-left), where the layout put a window or a view.
#include <glm/glm.hpp>

namespace studio {

struct ScreenRect {
  glm::vec2 min{0.0f}, max{0.0f};
  glm::vec2 size() const { return max - min; }
  bool valid() const { return max.x > min.x && max.y > min.y; }
};

} // namespace studio
