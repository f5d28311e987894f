#version 330 core
// mesh.vert: the blended head. One GL vertex per (position, UV) corner pair; a_vertex indexes the rig's positions.
layout(location = 0) in int a_vertex;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in float a_paintable;

uniform mat4 u_view_projection;

out vec3 v_position;  // blended model-space position (also captured by transform feedback in tests)
out vec3 v_normal;
out vec2 v_uv;
out float v_paintable;

void main() {
  vec3 p;
  vec3 n;
  blendVertex(a_vertex, p, n);
  v_position = p;
  v_normal = n;
  v_uv = a_uv;
  v_paintable = a_paintable;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
