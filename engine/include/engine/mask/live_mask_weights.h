#pragma once
// LiveMaskWeights: r_k(v) and m_k(q) kept up to date incrementally while masks are painted. A dab changes a small
// rectangle of texels; only the vertices that sample inside it and the Voronoi cell runs that cross it are
// recomputed, so the live feedback does not re-read the whole 1024^2 (or 2048^2) image after every dab.
//
// The results equal vertexRegionWeights() and markerRegionWeights() for the same masks: vertex rows are recomputed
// with the same bilinear sample, and each cell run's sum is recomputed whole and swapped into its marker's total
// (a double sum, so the running totals drift by rounding only, ~1e-12 relative; reset() starts them afresh).
#include <Eigen/Core>
#include <vector>

#include "engine/core/texel_rect.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/mask_image.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/mesh.h"

namespace engine {

class LiveMaskWeights {
public:
  // Computes everything from scratch and indexes the vertices and cell runs by texel row.
  // @param[in] sampling   vertexMaskSampling() of the rig; must outlive this object
  // @param[in] cells      markerCells() at the masks' resolution; must outlive this object (until the next reset)
  // @param[in] masks      normalized masks, cells' size, #regions >= 1
  // @param[in] marker_uv  #markers by 2, the UVs the cells were built from
  void reset(const VertexMaskSampling& sampling, const MarkerCells& cells, const MaskImage& masks,
             const Mesh::RowsX2f& marker_uv);
  // Brings both matrices up to date after the texels in `dirty` changed.
  // Precondition: reset() ran with masks of the same size and #regions; the masks changed only inside `dirty`.
  // @return false when nothing had to change (empty rect)
  bool update(const MaskImage& masks, const TexelRect& dirty);

  bool valid() const { return cells_ != nullptr; }
  // #V by #K, r(v, k) = r_k(v)
  const Eigen::MatrixXf& vertexWeights() const { return vertex_weights_; }
  // #markers by #K, m(q, k) = m_k(q)
  const Eigen::MatrixXf& markerWeights() const { return marker_weights_; }
  // Vertices and cell runs the last update() recomputed (for tests and the benchmark).
  int lastVertices() const { return last_vertices_; }
  int lastRuns() const { return last_runs_; }

private:
  void markerRow(const MaskImage& masks, int q);

  const VertexMaskSampling* sampling_ = nullptr;
  const MarkerCells* cells_ = nullptr;
  Mesh::RowsX2f marker_uv_;
  int width_ = 0, height_ = 0, regions_ = 0;
  Eigen::MatrixXf vertex_weights_, marker_weights_;
  // Sampled vertices ordered by the first texel row their bilinear footprint reads; row_vertex_begin_[y] indexes it.
  std::vector<int> vertex_order_;
  std::vector<int> row_vertex_begin_; // height + 1
  std::vector<int> vertex_x0_;        // #V: first texel column of the footprint
  // Cell runs: row_run_begin_[y] is the first run of row y (runs are in row order); run_sums_ is #runs * #K.
  std::vector<int> row_run_begin_; // height + 1
  std::vector<double> run_sums_;
  Eigen::MatrixXd totals_; // #markers by #K
  std::vector<int> dirty_markers_;
  std::vector<char> marker_touched_;
  int last_vertices_ = 0, last_runs_ = 0;
};

} // namespace engine
