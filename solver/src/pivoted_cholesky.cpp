#include "pivoted_cholesky.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace solver::detail {

int pivotedCholesky(Eigen::Ref<Eigen::MatrixXd> A, std::vector<int>& perm, double relative_tolerance) {
  const int r = static_cast<int>(A.rows());
  assert(A.cols() == r && "pivotedCholesky needs a square matrix");
  assert(static_cast<int>(perm.size()) >= r && "perm must be presized (no allocation in the solve path)");
  for (int j = 0; j < r; ++j)
    perm[j] = j;

  double max_diag = 0.0;
  for (int j = 0; j < r; ++j)
    max_diag = std::max(max_diag, A(j, j));
  const double tolerance = relative_tolerance * max_diag;
  if (!(max_diag > 0.0)) return 0;

  for (int k = 0; k < r; ++k) {
    // choose the largest remaining diagonal; ties keep the lower index so the result is deterministic
    int pivot = k;
    for (int j = k + 1; j < r; ++j)
      if (A(j, j) > A(pivot, pivot)) pivot = j;
    if (!(A(pivot, pivot) > tolerance)) return k;
    if (pivot != k) {
      // symmetric swap of rows/columns k and pivot, lower triangle only
      std::swap(perm[k], perm[pivot]);
      std::swap(A(k, k), A(pivot, pivot));
      for (int j = 0; j < k; ++j)
        std::swap(A(k, j), A(pivot, j));
      for (int i = k + 1; i < pivot; ++i)
        std::swap(A(i, k), A(pivot, i));
      for (int i = pivot + 1; i < r; ++i)
        std::swap(A(i, k), A(i, pivot));
    }
    const double lkk = std::sqrt(A(k, k));
    A(k, k) = lkk;
    const double inv = 1.0 / lkk;
    for (int i = k + 1; i < r; ++i)
      A(i, k) *= inv;
    // Schur complement update of the trailing lower triangle, column by column (contiguous in column-major)
    for (int j = k + 1; j < r; ++j) {
      const double ljk = A(j, k);
      if (ljk == 0.0) continue;
      for (int i = j; i < r; ++i)
        A(i, j) -= A(i, k) * ljk;
    }
  }
  return r;
}

} // namespace solver::detail
