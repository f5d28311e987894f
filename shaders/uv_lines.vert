#version 330 core
// uv_lines.vert: UV layout edges and marker dots in the UV view.
layout(location = 0) in vec2 a_uv;
layout(location = 1) in vec3 a_colour;
uniform vec4 u_uv_to_ndc;  // ndc = uv * xy + zw
uniform float u_point_size;
out vec3 v_colour;

void main() {
  v_colour = a_colour;
  gl_Position = vec4(a_uv * u_uv_to_ndc.xy + u_uv_to_ndc.zw, 0.0, 1.0);
  gl_PointSize = u_point_size;
}
