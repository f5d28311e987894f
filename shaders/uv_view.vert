#version 330 core
// uv_view.vert: the unit UV square, placed by the UV view's pan and zoom.
layout(location = 0) in vec2 a_uv;
uniform vec4 u_uv_to_ndc;  // ndc = uv * xy + zw
out vec2 v_uv;

void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_uv * u_uv_to_ndc.xy + u_uv_to_ndc.zw, 0.0, 1.0);
}
