#pragma once
// Per-marker region weights m_k(q): how much of each painted region a marker's UV Voronoi cell holds.
#include <Eigen/Core>

#include "engine/mask/marker_cells.h"
#include "engine/mask/mask_image.h"
#include "engine/project/mesh.h"

namespace engine {

struct Rig;

// Mean of every normalized region mask over every marker's cell.
//
// m_k(q) = (1 / |C_q|) sum_{t in C_q} mask_k(t), with C_q the texels labelled q in `cells`. An empty cell (no texel
// is nearest to q, or q's cell has no paintable texel) uses the mask at the texel under the marker's UV instead:
// x = floor(u * W), y = floor((1 - v) * H), clamped to the image. Since the masks are normalized, each row sums to 1.
//
// This is the part that changes while masks are painted; it reads every texel once (on all cores), so it can run
// live. The cells are reused as long as the markers and the resolution stay the same.
//
// @param[in] cells      markerCells() for the same resolution as `masks`
// @param[in] masks      normalized masks (MaskImage::normalize()), masks.width x masks.height == cells' size
// @param[in] marker_uv  #markers by 2, the UVs `cells` was computed from
// @return #markers by #regions matrix m, m(q, k) = m_k(q).
Eigen::MatrixXf markerRegionWeights(const MarkerCells& cells, const MaskImage& masks, const Mesh::RowsX2f& marker_uv);

// Convenience for one-off use: rasterizes the rig's paintable faces at the masks' resolution (uvCoverage()), builds
// the cells (markerCells()) and averages (the overload above). Keep the coverage and cells to repeat it cheaply.
// @param[in] rig        its neutral's UVs and paintable_faces
// @param[in] masks      normalized masks
// @param[in] marker_uv  #markers by 2 marker UVs, finite
// @return #markers by #regions matrix m, m(q, k) = m_k(q).
Eigen::MatrixXf markerRegionWeights(const Rig& rig, const MaskImage& masks, const Mesh::RowsX2f& marker_uv);

} // namespace engine
