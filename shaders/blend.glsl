// blend.glsl: the per-vertex localized blend, shared by mesh.vert and markers.vert (prepended after #version).
//
//   position(v) = neutral(v) + sum_i c_i(v) delta_i(v),   c_i(v) = sum_k r_k(v) w_k(i)
//
// The same formula as engine::LocalizedBlend; normals are blended the same way from per-shape normal deltas.
uniform samplerBuffer u_neutral;  // RGB32F, 2 texels per vertex: position, normal
uniform samplerBuffer u_deltas;   // RGB32F, 2 texels per (vertex v, shape i) at 2 * (v * #S + i): position, normal delta
uniform samplerBuffer u_regions;  // R32F, r_k(v) at v * #K + k
uniform samplerBuffer u_weights;  // R32F, w_k(i) at k * #S + i (this frame's solve)
uniform int u_shape_count;        // #S
uniform int u_region_count;       // #K

void blendVertex(int v, out vec3 position, out vec3 normal) {
  position = texelFetch(u_neutral, 2 * v).xyz;
  normal = texelFetch(u_neutral, 2 * v + 1).xyz;
  for (int i = 0; i < u_shape_count; ++i) {
    float c = 0.0;
    for (int k = 0; k < u_region_count; ++k)
      c += texelFetch(u_regions, v * u_region_count + k).r * texelFetch(u_weights, k * u_shape_count + i).r;
    if (c != 0.0) {
      int t = 2 * (v * u_shape_count + i);
      position += c * texelFetch(u_deltas, t).xyz;
      normal += c * texelFetch(u_deltas, t + 1).xyz;
    }
  }
}
