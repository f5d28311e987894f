#pragma once
// MarkerCells: the UV Voronoi cells of the markers, restricted to the paintable texels (the paper's rule for
// averaging a region mask around a marker). Depends on the coverage and the marker UVs, not on the mask values.
#include <vector>

#include "engine/mask/uv_coverage.h"
#include "engine/project/mesh.h"

namespace engine {

// A horizontal run of texels of one row that belong to the same cell.
struct CellRun {
  int y = 0;       // row, from the top
  int x_begin = 0; // first texel
  int x_end = 0;   // one past the last texel
  int marker = 0;  // the cell's marker
};

struct MarkerCells {
  int width = 0;
  int height = 0;
  int marker_count = 0;
  // width * height, row-major from the top row: the marker whose cell holds the texel, -1 for uncovered texels.
  std::vector<int> label;
  // #markers: texels in each cell (0 = empty cell).
  std::vector<int> texel_count;
  // The labelled texels as row runs, in row order: what markerRegionWeights() sums over (no per-texel label reads).
  std::vector<CellRun> runs;

  int at(int x, int y) const { return label[static_cast<size_t>(y) * width + x]; }
};

// Squared UV distance used by the Voronoi assignment, in double (exposed so that reference implementations compare
// exactly the same numbers).
inline double uvDistanceSquared(double u, double v, float marker_u, float marker_v) {
  const double du = u - marker_u, dv = v - marker_v;
  return du * du + dv * dv;
}

// Assigns every covered texel to its nearest marker in UV.
//
// label(x, y) = argmin_q uvDistanceSquared(texelCenterU(x), texelCenterV(y), uv_q), ties to the lower q, for texels
// with coverage.at(x, y); -1 elsewhere. Exact (the same result as testing every marker at every texel): the image is
// split into 16x16 blocks, each block keeps only the markers that can be nearest to some point of it (distance to
// the block <= the smallest farthest-distance), and each texel tests only those, in index order.
//
// @param[in] coverage   paintable texels (uvCoverage())
// @param[in] marker_uv  #markers by 2 marker UVs (u right, v up; may lie outside [0,1] or outside every triangle);
//                       all finite
// @return the cells. Runs on all cores; about 10 ms for 85 markers on 2048x2048.
MarkerCells markerCells(const UvCoverage& coverage, const Mesh::RowsX2f& marker_uv);

} // namespace engine
