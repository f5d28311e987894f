#pragma once
// markerResiduals: how well one solved frame fits each marker (the studio's residual heat).
#include <Eigen/Core>
#include <cstdint>

namespace engine {

// Per-marker distance between the solve's reconstruction and the target:
//
//   r_q = || sum_k a_qk (S_0 + D x_k)_q / sum_k a_qk  -  t_q ||,   D = [S_1 - S_0, ..., S_nb - S_0]
//
// i.e. each region's fitted marker position blended by the marker's region weights (the global solve has one region
// with a_q = 1, giving || (S w - t)_q ||). A marker with sum_k a_qk = 0 uses the plain mean over the regions.
//
// @param[in] S        3*#markers by (#shapes+1) basis, neutral first (mm)
// @param[in] W        #shapes by #regions: column k is region k's non-neutral weights x_k
// @param[in] A        #markers by #regions marker weights a_qk >= 0
// @param[in] t        3*#markers targets (mm)
// @param[in] present  #markers flags, or nullptr when all are present
// @return #markers residuals in mm; NaN for markers that are not present (or have a non-finite target)
Eigen::VectorXf markerResiduals(const Eigen::MatrixXd& S, const Eigen::MatrixXd& W, const Eigen::MatrixXd& A,
                                const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present);

} // namespace engine
