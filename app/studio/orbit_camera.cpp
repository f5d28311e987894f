#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace studio {

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx * 0.008f;
  pitch = std::clamp(pitch + dy * 0.008f, -1.55f, 1.55f);
}

void OrbitCamera::pan(float dx, float dy, float viewport_height) {
  // World units per pixel at the target's depth, so the grabbed point stays under the cursor.
  const float units = 2.0f * distance * std::tan(fov_y * 0.5f) / std::max(viewport_height, 1.0f);
  const glm::mat4 v = view();
  const glm::vec3 right(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 up(v[0][1], v[1][1], v[2][1]);
  target += (-dx * right + dy * up) * units;
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::exp(-steps * 0.15f), scene_radius * 0.05f, scene_radius * 50.0f);
}

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi) {
  target = 0.5f * (lo + hi);
  scene_radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  distance = scene_radius / std::sin(fov_y * 0.5f) * 0.85f;
}

glm::vec3 OrbitCamera::eye() const {
  const glm::vec3 offset(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
  return target + distance * offset;
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float near_plane = std::max(distance - 3.0f * scene_radius, distance * 0.01f);
  const float far_plane = distance + 3.0f * scene_radius;
  return glm::perspective(fov_y, std::max(aspect, 1e-3f), near_plane, far_plane);
}

} // namespace studio
