#include "engine/marker_residuals.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace engine {

Eigen::VectorXf markerResiduals(const Eigen::MatrixXd& S, const Eigen::MatrixXd& W, const Eigen::MatrixXd& A,
                                const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present) {
  const Eigen::Index markers = S.rows() / 3, shapes = S.cols() - 1, regions = W.cols();
  assert(W.rows() == shapes && "W has one row per non-neutral shape");
  assert(A.rows() == markers && A.cols() == regions && "A is #markers by #regions");
  assert(t.size() == S.rows() && "one target per marker coordinate");
  Eigen::VectorXf r(markers);
  // Region fits of every marker at once: P = S_0 1^T + D W, 3*#markers by #regions.
  const Eigen::MatrixXd D = S.rightCols(shapes).colwise() - S.col(0);
  const Eigen::MatrixXd P = (D * W).colwise() + S.col(0);
  for (Eigen::Index q = 0; q < markers; ++q) {
    const Eigen::Vector3d target = t.segment<3>(3 * q);
    if ((present != nullptr && !present[q]) || !target.allFinite()) {
      r[q] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const double total = A.row(q).sum();
    Eigen::Vector3d fit = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < regions; ++k)
      fit += (total > 0.0 ? A(q, k) / total : 1.0 / static_cast<double>(regions)) * P.block<3, 1>(3 * q, k);
    r[q] = static_cast<float>((fit - target).norm());
  }
  return r;
}

} // namespace engine
