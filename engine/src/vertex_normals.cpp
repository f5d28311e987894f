#include "engine/project/vertex_normals.h"

#include <Eigen/Geometry>
#include <cassert>

namespace engine {

Mesh::RowsX3f vertexNormals(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F) {
  assert((F.size() == 0 || (F.minCoeff() >= 0 && F.maxCoeff() < V.rows())) && "face index out of range");
  // Accumulate in double: a vertex of a fine mesh sums many small cross products.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> sum = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector3d p0 = V.row(F(t, 0)).cast<double>().transpose();
    const Eigen::Vector3d p1 = V.row(F(t, 1)).cast<double>().transpose();
    const Eigen::Vector3d p2 = V.row(F(t, 2)).cast<double>().transpose();
    const Eigen::RowVector3d n = (p1 - p0).cross(p2 - p0).transpose();
    for (int c = 0; c < 3; ++c)
      sum.row(F(t, c)) += n;
  }
  Mesh::RowsX3f N(V.rows(), 3);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const double length = sum.row(v).norm();
    if (length > 0.0)
      N.row(v) = (sum.row(v) / length).cast<float>();
    else
      N.row(v) << 0.0f, 0.0f, 1.0f;
  }
  return N;
}

} // namespace engine
