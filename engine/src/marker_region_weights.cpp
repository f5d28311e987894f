#include "engine/mask/marker_region_weights.h"

#include <cassert>

#include "engine/mask/uv_coverage.h"
#include "engine/project/rig.h"
#include "parallel_for.h"

namespace engine {
namespace {

// Sum of n floats: 8 float lanes over chunks of 64 (which the compiler vectorizes), folded into a double per chunk,
// so the float partial sums never hold more than 8 values.
double rangeSum(const float* p, int n) {
  constexpr int kLanes = 8, kChunk = 64;
  double total = 0.0;
  int i = 0;
  for (; i + kChunk <= n; i += kChunk) {
    float lane[kLanes] = {};
    for (int j = 0; j < kChunk; j += kLanes)
      for (int l = 0; l < kLanes; ++l)
        lane[l] += p[i + j + l];
    double chunk = 0.0;
    for (int l = 0; l < kLanes; ++l)
      chunk += lane[l];
    total += chunk;
  }
  for (; i < n; ++i)
    total += p[i];
  return total;
}

} // namespace

Eigen::MatrixXf markerRegionWeights(const MarkerCells& cells, const MaskImage& masks, const Mesh::RowsX2f& marker_uv) {
  assert(cells.width == masks.width && cells.height == masks.height && "cells and masks must have the same size");
  assert(cells.marker_count == marker_uv.rows() && "cells were built for a different marker count");
  const int markers = cells.marker_count, regions = masks.regions;
  const int width = masks.width;

  // Per-worker sums over the cells' row runs, in double: a cell can hold a million texels.
  const int run_count = static_cast<int>(cells.runs.size());
  const int workers = detail::workerCount(run_count);
  std::vector<Eigen::MatrixXd> sums(static_cast<size_t>(workers), Eigen::MatrixXd::Zero(markers, regions));
  detail::parallelFor(run_count, [&](int begin, int end, int worker) {
    Eigen::MatrixXd& sum = sums[static_cast<size_t>(worker)];
    for (int i = begin; i < end; ++i) {
      const CellRun& run = cells.runs[static_cast<size_t>(i)];
      const size_t offset = static_cast<size_t>(run.y) * width;
      for (int k = 0; k < regions; ++k)
        sum(run.marker, k) += rangeSum(masks.plane(k) + offset + run.x_begin, run.x_end - run.x_begin);
    }
  });
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(markers, regions);
  for (const Eigen::MatrixXd& sum : sums)
    total += sum;

  Eigen::MatrixXf m(markers, regions);
  for (int q = 0; q < markers; ++q) {
    const int count = cells.texel_count[static_cast<size_t>(q)];
    if (count > 0) {
      m.row(q) = (total.row(q) / count).cast<float>();
    } else {
      // Empty cell: the texel under the marker.
      const int x = masks.texelX(marker_uv(q, 0)), y = masks.texelY(marker_uv(q, 1));
      for (int k = 0; k < regions; ++k)
        m(q, k) = masks.at(k, x, y);
    }
  }
  return m;
}

Eigen::MatrixXf markerRegionWeights(const Rig& rig, const MaskImage& masks, const Mesh::RowsX2f& marker_uv) {
  const UvCoverage coverage = uvCoverage(rig.neutral, rig.paintable_faces, masks.width, masks.height);
  return markerRegionWeights(markerCells(coverage, marker_uv), masks, marker_uv);
}

} // namespace engine
