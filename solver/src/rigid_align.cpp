#include "solver/rigid_align.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cassert>

namespace solver {

RigidAlignResult rigidAlign(const Eigen::Ref<const Eigen::Matrix3Xd>& from,
                            const Eigen::Ref<const Eigen::Matrix3Xd>& to, const std::uint8_t* present) {
  assert(from.cols() == to.cols() && "from and to must have the same number of points");
  RigidAlignResult result;
  const int n = static_cast<int>(from.cols());
  Eigen::Vector3d from_mean = Eigen::Vector3d::Zero(), to_mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (present && !present[i]) continue;
    if (!from.col(i).allFinite() || !to.col(i).allFinite()) {
      result.error = "point " + std::to_string(i) + " is not finite";
      return result;
    }
    from_mean += from.col(i);
    to_mean += to.col(i);
    ++result.used;
  }
  if (result.used < 3) {
    result.error = "needs at least 3 points, got " + std::to_string(result.used);
    return result;
  }
  from_mean /= result.used;
  to_mean /= result.used;

  // cross-covariance H = sum (from - mean)(to - mean)^T, and the source's own scatter for the degeneracy test
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero(), scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    if (present && !present[i]) continue;
    const Eigen::Vector3d a = from.col(i) - from_mean, b = to.col(i) - to_mean;
    H.noalias() += a * b.transpose();
    scatter.noalias() += a * a.transpose();
  }
  // Collinear (or coincident) points leave the rotation about their line free: the scatter's second singular value
  // vanishes. Three points spread over a plane are enough.
  Eigen::JacobiSVD<Eigen::Matrix3d> scatter_svd(scatter);
  const Eigen::Vector3d spread = scatter_svd.singularValues();
  if (!(spread[1] > 1e-10 * spread[0]) || !(spread[0] > 0.0)) {
    result.error = "the points are collinear or coincident, so the rotation is undetermined";
    return result;
  }

  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  // reflection guard: flip the weakest axis so that det(R) = +1
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((V * U.transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  result.transform.R = V * D * U.transpose();
  result.transform.t = to_mean - result.transform.R * from_mean;

  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    if (present && !present[i]) continue;
    sum2 += (result.transform.apply(from.col(i)) - to.col(i)).squaredNorm();
  }
  result.rms = std::sqrt(sum2 / result.used);
  return result;
}

} // namespace solver
