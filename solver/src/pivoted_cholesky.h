#pragma once
// Pivoted Cholesky of a small dense PSD matrix, with rank detection. Private to the solver.
#include <Eigen/Core>
#include <vector>

namespace solver::detail {

// Factorizes P A P^T = L L^T for the leading `rank` pivots, with diagonal pivoting (largest remaining first).
// @param[in,out] A     r by r symmetric PSD (only the lower triangle is read); out: L in its lower triangle, in
//                      pivoted order, with the trailing (r-rank) block holding the Schur complement's remainder
// @param[out]    perm  r; perm[j] = original index of pivoted row j
// @param[in]     relative_tolerance  a pivot below relative_tolerance * max(diag A) counts as zero
// @return the numerical rank.
int pivotedCholesky(Eigen::Ref<Eigen::MatrixXd> A, std::vector<int>& perm, double relative_tolerance);

} // namespace solver::detail
