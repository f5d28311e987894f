#version 330 core
// uv_view.frag: the region masks as colours (the texture the painter edits), over a dark checker.
in vec2 v_uv;
uniform sampler2DArray u_mask;
uniform int u_mask_regions;
uniform vec3 u_region_colour[16];
uniform float u_region_visible[16];
uniform float u_mask_opacity;
out vec4 o_colour;

void main() {
  vec2 cell = floor(v_uv * 32.0);
  vec3 colour = mix(vec3(0.16), vec3(0.20), mod(cell.x + cell.y, 2.0));
  vec3 tint = vec3(0.0);
  float cover = 0.0;
  for (int k = 0; k < u_mask_regions && k < 16; ++k) {
    float m = texture(u_mask, vec3(v_uv.x, 1.0 - v_uv.y, float(k))).r * u_region_visible[k];
    tint += m * u_region_colour[k];
    cover += m;
  }
  if (cover > 0.0) colour = mix(colour, tint / cover, clamp(0.25 + 0.75 * u_mask_opacity, 0.0, 1.0) * clamp(cover, 0.0, 1.0));
  o_colour = vec4(colour, 1.0);
}
