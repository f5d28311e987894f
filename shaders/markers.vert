#version 330 core
// markers.vert: one point per marker, riding on the blended surface (barycentric in a paintable triangle).
layout(location = 0) in ivec3 a_corners;  // the triangle's position indices
layout(location = 1) in vec3 a_bary;      // barycentric coordinates of the marker in it
layout(location = 2) in vec3 a_colour;    // mix of region colours by m_k(q)

uniform mat4 u_view_projection;
uniform float u_point_size;  // pixels

out vec3 v_colour;

void main() {
  vec3 p = vec3(0.0);
  for (int c = 0; c < 3; ++c) {
    vec3 pc;
    vec3 nc;
    blendVertex(a_corners[c], pc, nc);
    p += a_bary[c] * (pc + 0.15 * normalize(nc));  // lift slightly off the skin so the point is not z-fighting
  }
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(p, 1.0);
  gl_PointSize = u_point_size;
}
