#include "engine/mask/live_mask_weights.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "engine/mask/mask_bilinear.h"

namespace engine {
namespace {

// The first texel (column, row) maskBilinear() reads for (u, v); it also reads the next column and row.
void footprint(const MaskImage& masks, float u, float v, int& x0, int& y0) {
  const double s = std::clamp(double(u) * masks.width - 0.5, 0.0, masks.width - 1.0);
  const double t = std::clamp((1.0 - double(v)) * masks.height - 0.5, 0.0, masks.height - 1.0);
  x0 = static_cast<int>(std::floor(s));
  y0 = static_cast<int>(std::floor(t));
}

double runSum(const float* p, int n) {
  double total = 0.0;
  for (int i = 0; i < n; ++i)
    total += p[i];
  return total;
}

} // namespace

void LiveMaskWeights::reset(const VertexMaskSampling& sampling, const MarkerCells& cells, const MaskImage& masks,
                            const Mesh::RowsX2f& marker_uv) {
  assert(cells.width == masks.width && cells.height == masks.height && "cells and masks must have the same size");
  assert(cells.marker_count == marker_uv.rows() && "cells were built for a different marker count");
  sampling_ = &sampling;
  cells_ = &cells;
  marker_uv_ = marker_uv;
  width_ = masks.width, height_ = masks.height, regions_ = masks.regions;
  vertex_weights_ = vertexRegionWeights(sampling, masks);

  // [SECTION] Vertices by footprint row
  const int n = static_cast<int>(sampling.source.size());
  vertex_x0_.assign(static_cast<size_t>(n), 0);
  std::vector<int> row_of(static_cast<size_t>(n), -1);
  row_vertex_begin_.assign(static_cast<size_t>(height_) + 1, 0);
  for (int v = 0; v < n; ++v) {
    if (sampling.source[static_cast<size_t>(v)] < 0) continue; // constant 1/K, never changes
    int x0 = 0, y0 = 0;
    footprint(masks, sampling.uv(v, 0), sampling.uv(v, 1), x0, y0);
    vertex_x0_[v] = x0;
    row_of[v] = y0;
    ++row_vertex_begin_[static_cast<size_t>(y0) + 1];
  }
  for (int y = 0; y < height_; ++y)
    row_vertex_begin_[y + 1] += row_vertex_begin_[y];
  vertex_order_.assign(static_cast<size_t>(row_vertex_begin_[height_]), 0);
  std::vector<int> fill(row_vertex_begin_.begin(), row_vertex_begin_.end() - 1);
  for (int v = 0; v < n; ++v)
    if (row_of[v] >= 0) vertex_order_[static_cast<size_t>(fill[row_of[v]]++)] = v;

  // [SECTION] Cell runs by row, and their sums
  const int runs = static_cast<int>(cells.runs.size());
  row_run_begin_.assign(static_cast<size_t>(height_) + 1, runs);
  for (int i = runs - 1; i >= 0; --i)
    row_run_begin_[cells.runs[i].y] = i;
  for (int y = height_ - 1; y >= 0; --y)
    row_run_begin_[y] = std::min(row_run_begin_[y], row_run_begin_[y + 1]);
  run_sums_.assign(static_cast<size_t>(runs) * regions_, 0.0);
  totals_.setZero(cells.marker_count, regions_);
  for (int i = 0; i < runs; ++i) {
    const CellRun& run = cells.runs[i];
    for (int k = 0; k < regions_; ++k) {
      const double s =
          runSum(masks.plane(k) + static_cast<size_t>(run.y) * width_ + run.x_begin, run.x_end - run.x_begin);
      run_sums_[static_cast<size_t>(i) * regions_ + k] = s;
      totals_(run.marker, k) += s;
    }
  }
  marker_weights_.resize(cells.marker_count, regions_);
  marker_touched_.assign(static_cast<size_t>(cells.marker_count), 0);
  for (int q = 0; q < cells.marker_count; ++q)
    markerRow(masks, q);
  last_vertices_ = n;
  last_runs_ = runs;
}

void LiveMaskWeights::markerRow(const MaskImage& masks, int q) {
  const int count = cells_->texel_count[static_cast<size_t>(q)];
  if (count > 0) {
    marker_weights_.row(q) = (totals_.row(q) / count).cast<float>();
    return;
  }
  // Empty cell: the texel under the marker (as markerRegionWeights()).
  const int x = masks.texelX(marker_uv_(q, 0)), y = masks.texelY(marker_uv_(q, 1));
  for (int k = 0; k < regions_; ++k)
    marker_weights_(q, k) = masks.at(k, x, y);
}

bool LiveMaskWeights::update(const MaskImage& masks, const TexelRect& dirty_in) {
  assert(valid() && "reset() first");
  assert(masks.width == width_ && masks.height == height_ && masks.regions == regions_ && "the masks changed shape");
  last_vertices_ = last_runs_ = 0;
  TexelRect dirty = dirty_in;
  dirty.x0 = std::max(dirty.x0, 0), dirty.y0 = std::max(dirty.y0, 0);
  dirty.x1 = std::min(dirty.x1, width_), dirty.y1 = std::min(dirty.y1, height_);
  if (dirty.empty()) return false;

  // [SECTION] Vertices: a footprint starting at (x0, y0) reads x0..x0+1, y0..y0+1.
  std::vector<float> sample(static_cast<size_t>(regions_));
  for (int y = std::max(dirty.y0 - 1, 0); y < dirty.y1; ++y)
    for (int i = row_vertex_begin_[y]; i < row_vertex_begin_[y + 1]; ++i) {
      const int v = vertex_order_[static_cast<size_t>(i)];
      const int x0 = vertex_x0_[static_cast<size_t>(v)];
      if (x0 + 1 < dirty.x0 || x0 >= dirty.x1) continue;
      maskBilinear(masks, sampling_->uv(v, 0), sampling_->uv(v, 1), sample.data());
      for (int k = 0; k < regions_; ++k)
        vertex_weights_(v, k) = sample[static_cast<size_t>(k)];
      ++last_vertices_;
    }

  // [SECTION] Cell runs crossing the rect: swap their sums into the totals.
  dirty_markers_.clear();
  for (int y = dirty.y0; y < dirty.y1; ++y)
    for (int i = row_run_begin_[y]; i < row_run_begin_[y + 1]; ++i) {
      const CellRun& run = cells_->runs[static_cast<size_t>(i)];
      if (run.x_end <= dirty.x0 || run.x_begin >= dirty.x1) continue;
      const float* row = nullptr;
      for (int k = 0; k < regions_; ++k) {
        row = masks.plane(k) + static_cast<size_t>(run.y) * width_;
        const double s = runSum(row + run.x_begin, run.x_end - run.x_begin);
        double& old = run_sums_[static_cast<size_t>(i) * regions_ + k];
        totals_(run.marker, k) += s - old;
        old = s;
      }
      if (!marker_touched_[static_cast<size_t>(run.marker)]) {
        marker_touched_[static_cast<size_t>(run.marker)] = 1;
        dirty_markers_.push_back(run.marker);
      }
      ++last_runs_;
    }
  // Markers with an empty cell read the texel under them.
  for (int q = 0; q < cells_->marker_count; ++q)
    if (cells_->texel_count[static_cast<size_t>(q)] == 0 &&
        dirty.contains(masks.texelX(marker_uv_(q, 0)), masks.texelY(marker_uv_(q, 1))))
      dirty_markers_.push_back(q), marker_touched_[static_cast<size_t>(q)] = 1;
  for (const int q : dirty_markers_) {
    markerRow(masks, q);
    marker_touched_[static_cast<size_t>(q)] = 0;
  }
  return true;
}

} // namespace engine
