#pragma once
// Private: exact nearest-point queries in 3D with a uniform grid (used to give non-paintable vertices the mask
// weights of the nearest paintable vertex).
#include <Eigen/Core>
#include <vector>

#include "engine/project/mesh.h"

namespace engine::detail {

class NearestPointGrid {
public:
  // Indexes the rows `ids` of V (any order; ids must be distinct and valid rows).
  NearestPointGrid(const Mesh::RowsX3f& V, const std::vector<int>& ids);

  // The id minimizing the squared distance (in double, dx^2 + dy^2 + dz^2) to p, ties to the lower id; -1 if empty.
  int nearest(const Eigen::Vector3f& p) const;

private:
  const Mesh::RowsX3f& V_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  Eigen::Vector3i dims_ = Eigen::Vector3i::Ones();
  std::vector<int> cell_start_; // dims product + 1 offsets into ids_
  std::vector<int> ids_;        // point ids grouped by cell

  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
};

} // namespace engine::detail
