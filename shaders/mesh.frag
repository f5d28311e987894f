#version 330 core
// mesh.frag: lit skin with the region masks as a colour overlay.
in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in float v_paintable;

uniform sampler2DArray u_mask;         // layer k = region k, row 0 = the image's top row (v = 1)
uniform int u_mask_regions;            // #K layers (0 = no overlay)
uniform vec3 u_region_colour[32];
uniform float u_region_visible[32];    // 0 or 1 (hide / solo)
uniform float u_mask_opacity;          // [0, 1]
uniform vec3 u_eye;                    // camera position, model space
uniform vec3 u_base_colour;
uniform int u_flat;                    // 1: draw u_flat_colour (wireframe pass)
uniform vec4 u_flat_colour;

out vec4 o_colour;

void main() {
  if (u_flat == 1) {
    o_colour = u_flat_colour;
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 view = normalize(u_eye - v_position);
  if (!gl_FrontFacing) n = -n;
  vec3 albedo = u_base_colour;
  if (u_mask_regions > 0 && v_paintable > 0.5) {
    vec3 tint = vec3(0.0);
    float cover = 0.0;
    for (int k = 0; k < u_mask_regions && k < 32; ++k) {
      float m = texture(u_mask, vec3(v_uv.x, 1.0 - v_uv.y, float(k))).r * u_region_visible[k];
      tint += m * u_region_colour[k];
      cover += m;
    }
    if (cover > 0.0) albedo = mix(albedo, tint / cover, u_mask_opacity * clamp(cover, 0.0, 1.0));
  }
  // Key light above-left of the camera, a cool fill from the other side, a rim from behind.
  vec3 key = normalize(view + vec3(-0.4, 0.6, 0.2));
  vec3 fill = normalize(view + vec3(0.7, -0.1, 0.0));
  float diffuse = 0.75 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0);
  float rim = pow(1.0 - max(dot(n, view), 0.0), 3.0) * 0.25;
  vec3 h = normalize(key + view);
  float specular = 0.12 * pow(max(dot(n, h), 0.0), 32.0);
  vec3 colour = albedo * (0.18 + diffuse) + vec3(specular + rim);
  o_colour = vec4(pow(colour, vec3(1.0 / 1.1)), 1.0);
}
