#include "uv_view_camera.h"

#include <algorithm>
#include <cmath>

namespace studio {

glm::vec2 UvViewCamera::uvToScreen(const glm::vec2& uv) const {
  const glm::vec2 middle = 0.5f * (rect.min + rect.max);
  return middle + glm::vec2(uv.x - centre.x, -(uv.y - centre.y)) * zoom;
}

glm::vec2 UvViewCamera::screenToUv(const glm::vec2& screen) const {
  const glm::vec2 middle = 0.5f * (rect.min + rect.max);
  const glm::vec2 d = (screen - middle) / std::max(zoom, 1e-6f);
  return centre + glm::vec2(d.x, -d.y);
}

void UvViewCamera::fit() {
  centre = glm::vec2(0.5f);
  const glm::vec2 size = rect.size();
  zoom = rect.valid() ? 0.96f * std::min(size.x, size.y) : 0.0f;
}

void UvViewCamera::zoomAbout(const glm::vec2& screen, float steps) {
  const glm::vec2 before = screenToUv(screen);
  zoom = std::clamp(zoom * std::exp(steps * 0.15f), 20.0f, 200000.0f);
  centre += before - screenToUv(screen);
}

void UvViewCamera::pan(const glm::vec2& pixels) {
  centre -= glm::vec2(pixels.x, -pixels.y) / zoom;
}

} // namespace studio
