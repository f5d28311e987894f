#include "nearest_point_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace engine::detail {

NearestPointGrid::NearestPointGrid(const Mesh::RowsX3f& V, const std::vector<int>& ids) : V_(V) {
  if (ids.empty()) return;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const int id : ids) {
    assert(id >= 0 && id < V.rows() && "point id out of range");
    const Eigen::Vector3d p = V.row(id).cast<double>().transpose();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // About two points per cell; flat or tiny clouds still get a positive cell size.
  const Eigen::Vector3d extent = hi - lo;
  const double target_cells = std::max(1.0, ids.size() / 2.0);
  const double largest = std::max(extent.maxCoeff(), 1e-12);
  const double volume =
      std::max(extent.x(), largest / 256) * std::max(extent.y(), largest / 256) * std::max(extent.z(), largest / 256);
  cell_ = std::max(std::cbrt(volume / target_cells), largest / 256);
  origin_ = lo;
  for (int a = 0; a < 3; ++a)
    dims_[a] = std::clamp(static_cast<int>(std::floor(extent[a] / cell_)) + 1, 1, 256);

  // Counting sort of the ids by cell; ids within a cell keep ascending order.
  std::vector<int> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  const size_t cell_count = static_cast<size_t>(dims_.x()) * dims_.y() * dims_.z();
  cell_start_.assign(cell_count + 1, 0);
  std::vector<size_t> cell_of(sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i) {
    const Eigen::Vector3i c = cellOf(V.row(sorted[i]).transpose());
    cell_of[i] = (static_cast<size_t>(c.z()) * dims_.y() + c.y()) * dims_.x() + c.x();
    ++cell_start_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < cell_count; ++c)
    cell_start_[c + 1] += cell_start_[c];
  ids_.resize(sorted.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t i = 0; i < sorted.size(); ++i)
    ids_[static_cast<size_t>(fill[cell_of[i]]++)] = sorted[i];
}

Eigen::Vector3i NearestPointGrid::cellOf(const Eigen::Vector3f& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    const double s = (double(p[a]) - origin_[a]) / cell_;
    c[a] = s <= 0.0 ? 0 : static_cast<int>(std::min<double>(dims_[a] - 1, std::floor(s)));
  }
  return c;
}

int NearestPointGrid::nearest(const Eigen::Vector3f& p) const {
  if (ids_.empty()) return -1;
  const Eigen::Vector3i c = cellOf(p);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  const int max_ring = dims_.maxCoeff();
  for (int r = 0; r <= max_ring; ++r) {
    // Shell r (cells exactly r steps from c in some axis) holds points at least (r - 1) cells away from p; this also
    // holds for p outside the grid, since such points are at least as far from p as from p's projection onto the
    // grid, which lies in cell c. Stop only when that bound is strictly beyond the best distance, so that a tie
    // further out is still found.
    const double bound = (r - 1) * cell_;
    if (r >= 2 && best_d * (1.0 + 1e-9) < bound * bound) break;
    for (int z = c.z() - r; z <= c.z() + r; ++z) {
      if (z < 0 || z >= dims_.z()) continue;
      for (int y = c.y() - r; y <= c.y() + r; ++y) {
        if (y < 0 || y >= dims_.y()) continue;
        const bool y_face = z == c.z() - r || z == c.z() + r || y == c.y() - r || y == c.y() + r;
        for (int x = c.x() - r; x <= c.x() + r; x += (y_face || x == c.x() + r) ? 1 : 2 * r) {
          if (x < 0 || x >= dims_.x()) continue;
          const size_t cell = (static_cast<size_t>(z) * dims_.y() + y) * dims_.x() + x;
          for (int i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) {
            const int id = ids_[static_cast<size_t>(i)];
            const double dx = double(V_(id, 0)) - p.x(), dy = double(V_(id, 1)) - p.y(), dz = double(V_(id, 2)) - p.z();
            const double d = dx * dx + dy * dy + dz * dz;
            if (d < best_d || (d == best_d && id < best)) {
              best_d = d;
              best = id;
            }
          }
        }
      }
    }
  }
  return best;
}

} // namespace engine::detail
