#version 330 core
// uv_view.frag: the region masks as colours (the texture the painter edits), over a dark checker; optionally the
// markers' Voronoi cells filled by each marker's value (m_k(q) of the selected region) with their borders.
in vec2 v_uv;
uniform sampler2DArray u_mask;
uniform int u_mask_regions;
uniform vec3 u_region_colour[32];
uniform float u_region_visible[32];
uniform float u_mask_opacity;
uniform int u_show_cells;            // 1: draw the cell overlay
uniform isampler2D u_cells;          // marker index per texel (row 0 = top, v = 1), -1 outside the layout
uniform samplerBuffer u_cell_values; // one value in [0, 1] per marker
uniform vec3 u_cell_colour;          // colour of value 1 (the selected region's colour)
uniform float u_cell_opacity;
out vec4 o_colour;

int cellAt(ivec2 texel, ivec2 size) {
  return texelFetch(u_cells, clamp(texel, ivec2(0), size - 1), 0).r;
}

void main() {
  vec2 cell = floor(v_uv * 32.0);
  vec3 colour = mix(vec3(0.16), vec3(0.20), mod(cell.x + cell.y, 2.0));
  vec3 tint = vec3(0.0);
  float cover = 0.0;
  for (int k = 0; k < u_mask_regions && k < 32; ++k) {
    float m = texture(u_mask, vec3(v_uv.x, 1.0 - v_uv.y, float(k))).r * u_region_visible[k];
    tint += m * u_region_colour[k];
    cover += m;
  }
  if (cover > 0.0) colour = mix(colour, tint / cover, clamp(0.25 + 0.75 * u_mask_opacity, 0.0, 1.0) * clamp(cover, 0.0, 1.0));
  if (u_show_cells == 1) {
    ivec2 size = textureSize(u_cells, 0);
    ivec2 texel = ivec2(floor(vec2(v_uv.x, 1.0 - v_uv.y) * vec2(size)));
    if (all(greaterThanEqual(texel, ivec2(0))) && all(lessThan(texel, size))) {
      int label = cellAt(texel, size);
      if (label >= 0) {
        float value = clamp(texelFetch(u_cell_values, label).r, 0.0, 1.0);
        // Dark blue-grey at 0 to the region colour at 1: a marker that sees none of the region reads as empty.
        vec3 fill = mix(vec3(0.07, 0.08, 0.12), u_cell_colour, value);
        colour = mix(colour, fill, u_cell_opacity);
        // Cell borders: a neighbouring texel in another cell.
        bool border = cellAt(texel + ivec2(1, 0), size) != label || cellAt(texel + ivec2(0, 1), size) != label;
        if (border) colour = mix(colour, vec3(0.95), 0.55);
      }
    }
  }
  o_colour = vec4(colour, 1.0);
}
