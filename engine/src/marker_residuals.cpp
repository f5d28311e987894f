#include "engine/solve/marker_residuals.h"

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

Eigen::VectorXd regionFits(const Eigen::MatrixXd& S, const Eigen::MatrixXd& W, const Eigen::MatrixXd& A,
                           const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present) {
  const Eigen::Index markers = S.rows() / 3, shapes = S.cols() - 1, regions = W.cols();
  assert(W.rows() == shapes && A.rows() == markers && A.cols() == regions && t.size() == S.rows());
  const Eigen::MatrixXd D = S.rightCols(shapes).colwise() - S.col(0);
  const Eigen::MatrixXd P = (D * W).colwise() + S.col(0);
  Eigen::VectorXd fits(regions);
  for (Eigen::Index k = 0; k < regions; ++k) {
    double sum = 0.0, weight = 0.0;
    for (Eigen::Index q = 0; q < markers; ++q) {
      const double a2 = A(q, k) * A(q, k);
      const Eigen::Vector3d target = t.segment<3>(3 * q);
      if (a2 == 0.0 || (present != nullptr && !present[q]) || !target.allFinite()) continue;
      sum += a2 * (P.block<3, 1>(3 * q, k) - target).squaredNorm();
      weight += a2;
    }
    fits[k] = weight > 0.0 ? std::sqrt(sum / weight) : std::numeric_limits<double>::quiet_NaN();
  }
  return fits;
}

double meanRegionFit(const Eigen::VectorXd& fits) {
  double sum = 0.0;
  int count = 0;
  for (Eigen::Index k = 0; k < fits.size(); ++k)
    if (std::isfinite(fits[k])) sum += fits[k], ++count;
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

} // namespace engine
