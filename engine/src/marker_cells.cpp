#include "engine/mask/marker_cells.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "parallel_for.h"

namespace engine {
namespace {

constexpr int kBlock = 16; // texels per block side: small enough that most blocks have one candidate marker

} // namespace

MarkerCells markerCells(const UvCoverage& coverage, const Mesh::RowsX2f& marker_uv) {
  assert(marker_uv.allFinite() && "marker UVs must be finite");
  const int width = coverage.width, height = coverage.height;
  const int markers = static_cast<int>(marker_uv.rows());
  MarkerCells cells;
  cells.width = width;
  cells.height = height;
  cells.marker_count = markers;
  cells.label.assign(static_cast<size_t>(width) * height, -1);
  cells.texel_count.assign(static_cast<size_t>(markers), 0);
  if (markers == 0 || width == 0 || height == 0) return cells;

  const int blocks_x = (width + kBlock - 1) / kBlock, blocks_y = (height + kBlock - 1) / kBlock;
  const int workers = detail::workerCount(blocks_y);
  std::vector<std::vector<int>> counts(static_cast<size_t>(workers), std::vector<int>(static_cast<size_t>(markers), 0));
  std::vector<std::vector<CellRun>> runs(static_cast<size_t>(workers));
  detail::parallelFor(blocks_y, [&](int by_begin, int by_end, int worker) {
    std::vector<int> candidates;
    candidates.reserve(static_cast<size_t>(markers));
    std::vector<int>& count = counts[static_cast<size_t>(worker)];
    for (int by = by_begin; by < by_end; ++by) {
      for (int bx = 0; bx < blocks_x; ++bx) {
        const int x0 = bx * kBlock, x1 = std::min(width, x0 + kBlock);
        const int y0 = by * kBlock, y1 = std::min(height, y0 + kBlock);
        bool any = false;
        for (int y = y0; y < y1 && !any; ++y)
          for (int x = x0; x < x1 && !any; ++x)
            any = coverage.covered[static_cast<size_t>(y) * width + x] != 0;
        if (!any) continue;
        // The block's texel centres span [u_lo, u_hi] x [v_lo, v_hi].
        const double u_lo = texelCenterU(x0, width), u_hi = texelCenterU(x1 - 1, width);
        const double v_lo = texelCenterV(y1 - 1, height), v_hi = texelCenterV(y0, height);
        // The nearest marker of any texel is at most `bound` away from it, where bound is the smallest distance
        // within which some marker reaches the whole block; markers nearer than that to the block are candidates.
        double bound = std::numeric_limits<double>::infinity();
        for (int q = 0; q < markers; ++q) {
          const double mu = marker_uv(q, 0), mv = marker_uv(q, 1);
          const double fu = std::max(std::abs(mu - u_lo), std::abs(mu - u_hi));
          const double fv = std::max(std::abs(mv - v_lo), std::abs(mv - v_hi));
          bound = std::min(bound, fu * fu + fv * fv);
        }
        // Slack so that rounding never drops a marker that ties or wins at some texel; extra candidates are harmless.
        bound = bound * (1.0 + 1e-9) + 1e-300;
        candidates.clear();
        for (int q = 0; q < markers; ++q) {
          const double mu = marker_uv(q, 0), mv = marker_uv(q, 1);
          const double nu = std::max({0.0, u_lo - mu, mu - u_hi});
          const double nv = std::max({0.0, v_lo - mv, mv - v_hi});
          if (nu * nu + nv * nv <= bound) candidates.push_back(q);
        }
        for (int y = y0; y < y1; ++y) {
          const double v = texelCenterV(y, height);
          const size_t row = static_cast<size_t>(y) * width;
          for (int x = x0; x < x1; ++x) {
            if (!coverage.covered[row + x]) continue;
            int best = candidates[0];
            if (candidates.size() > 1) {
              const double u = texelCenterU(x, width);
              double best_d = uvDistanceSquared(u, v, marker_uv(best, 0), marker_uv(best, 1));
              // Candidates are in index order and only a strictly smaller distance replaces: ties keep the lower q.
              for (size_t c = 1; c < candidates.size(); ++c) {
                const int q = candidates[c];
                const double d = uvDistanceSquared(u, v, marker_uv(q, 0), marker_uv(q, 1));
                if (d < best_d) {
                  best_d = d;
                  best = q;
                }
              }
            }
            cells.label[row + x] = best;
            ++count[static_cast<size_t>(best)];
          }
        }
      }
      // This band of rows is complete: cut it into runs of equal labels.
      std::vector<CellRun>& band_runs = runs[static_cast<size_t>(worker)];
      for (int y = by * kBlock; y < std::min(height, (by + 1) * kBlock); ++y) {
        const int* label = cells.label.data() + static_cast<size_t>(y) * width;
        for (int x = 0; x < width;) {
          if (label[x] < 0) {
            ++x;
            continue;
          }
          const int begin = x;
          while (x < width && label[x] == label[begin])
            ++x;
          band_runs.push_back({y, begin, x, label[begin]});
        }
      }
    }
  });
  for (const std::vector<CellRun>& band_runs : runs)
    cells.runs.insert(cells.runs.end(), band_runs.begin(), band_runs.end());
  for (const std::vector<int>& count : counts)
    for (int q = 0; q < markers; ++q)
      cells.texel_count[static_cast<size_t>(q)] += count[static_cast<size_t>(q)];
  return cells;
}

} // namespace engine
