#pragma once
// OrbitCamera: a turntable camera like Maya's and Blender's: it orbits a target point (yaw about +Y, pitch), pans
// the target in the view plane and dollies toward it. Y is up, the default view looks at the face from +Z.
#include <glm/glm.hpp>

namespace studio {

class OrbitCamera {
public:
  // Orbits by a mouse drag. @param[in] dx, dy  pixels (right, down)
  void orbit(float dx, float dy);
  // Pans the target so the point under the cursor follows it. @param[in] dx, dy  pixels; viewport_height  pixels
  void pan(float dx, float dy, float viewport_height);
  // Dollies: distance *= exp(-steps * 0.15). @param[in] steps  wheel notches (positive = closer)
  void zoom(float steps);
  // Frames a bounding box: target at its centre, distance so its bounding sphere fills the view.
  void frame(const glm::vec3& lo, const glm::vec3& hi);

  glm::mat4 view() const;
  // @param[in] aspect  width / height (> 0)
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;

  glm::vec3 target{0.0f};
  float yaw = 0.0f;           // radians about +Y; 0 looks along -Z (from +Z)
  float pitch = 0.0f;         // radians, clamped to (-89, 89) degrees
  float distance = 50.0f;     // model units from the target
  float fov_y = 0.6f;         // radians
  float scene_radius = 15.0f; // for the near/far planes
};

} // namespace studio
