#include "engine/mask/vertex_region_weights.h"

#include <cassert>

#include "engine/mask/mask_bilinear.h"
#include "nearest_point_grid.h"
#include "parallel_for.h"

namespace engine {

VertexMaskSampling vertexMaskSampling(const Mesh& neutral, const std::vector<bool>& paintable_faces) {
  assert((paintable_faces.empty() || paintable_faces.size() == static_cast<size_t>(neutral.faceCount())) &&
         "one flag per face");
  const int n = neutral.vertexCount();
  VertexMaskSampling sampling;
  sampling.paintable.assign(static_cast<size_t>(n), false);
  sampling.source.assign(static_cast<size_t>(n), -1);
  sampling.uv = Mesh::RowsX2f::Zero(n, 2);
  // First paintable corner of each vertex, in face order.
  for (int t = 0; t < neutral.faceCount(); ++t) {
    if (!paintable_faces.empty() && !paintable_faces[static_cast<size_t>(t)]) continue;
    for (int c = 0; c < 3; ++c) {
      const int v = neutral.F(t, c);
      if (sampling.paintable[static_cast<size_t>(v)]) continue;
      sampling.paintable[static_cast<size_t>(v)] = true;
      sampling.source[static_cast<size_t>(v)] = v;
      sampling.uv.row(v) = neutral.UV.row(neutral.FUV(t, c));
    }
  }
  std::vector<int> painted;
  for (int v = 0; v < n; ++v)
    if (sampling.paintable[static_cast<size_t>(v)]) painted.push_back(v);
  if (painted.empty()) return sampling;

  // The others (eyes, teeth, lashes) copy the nearest paintable vertex of the neutral.
  const detail::NearestPointGrid grid(neutral.V, painted);
  detail::parallelFor(n, [&](int begin, int end, int) {
    for (int v = begin; v < end; ++v) {
      if (sampling.paintable[static_cast<size_t>(v)]) continue;
      const int source = grid.nearest(neutral.V.row(v).transpose());
      sampling.source[static_cast<size_t>(v)] = source;
      sampling.uv.row(v) = sampling.uv.row(source);
    }
  });
  return sampling;
}

Eigen::MatrixXf vertexRegionWeights(const VertexMaskSampling& sampling, const MaskImage& masks) {
  assert(masks.regions >= 1 && masks.width >= 1 && masks.height >= 1 && "empty masks");
  const int n = static_cast<int>(sampling.source.size()), regions = masks.regions;
  Eigen::MatrixXf r(n, regions);
  detail::parallelFor(n, [&](int begin, int end, int) {
    std::vector<float> sample(static_cast<size_t>(regions));
    for (int v = begin; v < end; ++v) {
      if (sampling.source[static_cast<size_t>(v)] < 0) {
        r.row(v).setConstant(1.0f / regions);
        continue;
      }
      maskBilinear(masks, sampling.uv(v, 0), sampling.uv(v, 1), sample.data());
      for (int k = 0; k < regions; ++k)
        r(v, k) = sample[static_cast<size_t>(k)];
    }
  });
  return r;
}

} // namespace engine
