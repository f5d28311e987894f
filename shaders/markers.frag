#version 330 core
// markers.frag: a point sprite shaded like a small sphere with a dark outline.
in vec3 v_colour;
out vec4 o_colour;

void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(d, d);
  if (r2 > 1.0) discard;
  vec3 n = vec3(d.x, -d.y, sqrt(1.0 - r2));
  float light = 0.35 + 0.65 * max(dot(n, normalize(vec3(-0.4, 0.5, 0.8))), 0.0);
  vec3 colour = v_colour * light + vec3(0.25) * pow(max(n.z, 0.0), 24.0);
  if (r2 > 0.72) colour = vec3(0.05);
  o_colour = vec4(colour, 1.0);
}
