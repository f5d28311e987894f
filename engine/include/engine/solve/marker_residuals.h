#pragma once
// markerResiduals: how well one solved frame fits each marker (the studio's residual heat); regionFits: how well
// each region fits its weighted markers.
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

// The fit of each region on one frame, the quantity the solver minimizes without its regularization and the one
// RetargetSummary averages (so the studio's frame number and the take's mean agree):
//
//   fit_k = sqrt( sum_q a_qk^2 ||(S_0 + D x_k - t)_q||^2 / sum_q a_qk^2 )   over the present markers
//
// @return #regions fits in mm; NaN for a region that weights no present marker (it is not counted)
Eigen::VectorXd regionFits(const Eigen::MatrixXd& S, const Eigen::MatrixXd& W, const Eigen::MatrixXd& A,
                           const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present);

// The mean of the finite entries of regionFits() (the frame's fit over the regions that weight a marker); NaN if none.
double meanRegionFit(const Eigen::VectorXd& fits);

} // namespace engine
