#version 330 core
// uv_lines.frag: flat colour with a uniform alpha (the wireframe is drawn translucent).
in vec3 v_colour;
uniform float u_alpha;
uniform int u_round;  // 1: round point sprites
out vec4 o_colour;

void main() {
  if (u_round == 1) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(d, d);
    if (r2 > 1.0) discard;
    o_colour = vec4(r2 > 0.6 ? vec3(0.05) : v_colour, 1.0);
    return;
  }
  o_colour = vec4(v_colour, u_alpha);
}
