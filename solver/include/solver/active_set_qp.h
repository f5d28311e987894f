#pragma once
// An exact primal active-set method for the small dense QP behind every blendshape solve.
//
//   min_x  x^T Q x - 2 c^T x
//   s.t.   x >= 0 and, by mode,  sum(x) <= 1   (Constraint::simplex)
//                           or  x <= 1         (Constraint::box)
//
// Q (n by n, both triangles stored) is symmetric positive semi-definite; it may be singular (duplicate poses, a region
// that sees few markers). The feasible set is bounded, so a minimizer always exists; when it is not unique the method
// returns one deterministically. Each iteration solves the equality-constrained subproblem on the free variables with a
// Cholesky factorization of the reduced Hessian: updated in O(r^2) when one variable joins or leaves the free set,
// recomputed with diagonal pivoting (which detects rank) otherwise; directions of zero curvature are followed to the
// next constraint. A variable that a step leaves within 1e-14 of a bound is put on that bound. Between stationary
// points only the free part of the gradient is kept (rescaled after each Newton step); it is recomputed exactly over
// x's nonzeros wherever multipliers are read, and when `solve` returns.
//
// The problems are small (n of 20 to 50, about 10 free) and each frame changes the active set in several places, so
// the cost is in short loops rather than in arithmetic: the free variables' data is kept contiguous in factor order,
// the Newton step's forward-substituted right-hand side is carried along with the factor, and the scans over the
// variables (multipliers, ratio test, snapping) are written as vectorizable selects and reductions instead of
// branches on data.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solver/settings.h"

namespace solver {

// Where each variable sits in the working set.
enum class Bound : std::uint8_t { free, lower, upper };

// The working set: which bounds are held active, and (simplex only) whether sum(x) = 1 is held active.
struct WorkingSet {
  std::vector<Bound> bounds; // #n
  bool sum_active = false;

  // The working set of x = 0 (every lower bound active): the cold start.
  static WorkingSet coldStart(int n);
};

struct QpResult {
  bool converged = false;
  int iterations = 0;
  double kkt_residual = 0.0; // max violation of stationarity, dual feasibility and complementarity, relative
};

class ActiveSetQp {
public:
  // Allocates the workspace for problems of up to n variables. Nothing allocates after this.
  explicit ActiveSetQp(int n = 0);
  void resize(int n);
  int size() const { return n_; }
  // Q x - c at the x returned by the last solve.
  const Eigen::VectorXd& gradient() const { return g_; }

  // Solves the QP from a feasible start.
  // @param[in]     Q     n by n symmetric PSD
  // @param[in]     c     n linear term (the objective is x^T Q x - 2 c^T x)
  // @param[in]     mode  which constraint set
  // @param[in,out] x     n; in: a feasible point consistent with `ws` (the warm start), out: the minimizer
  // @param[in,out] ws    the working set at x; out: the working set at the minimizer
  // @param[in]     max_iterations  > 0
  // @param[in]     same_hessian  true promises that Q holds the same values as in the previous solve (of this object,
  //                since the last resize): its cached factorization is then reused, if Q is also the same matrix
  //                object (the cache points into its columns; another buffer with the same values is refactorized)
  // @return convergence flag, iterations and the relative KKT residual at the returned x.
  // Preconditions: x feasible; variables marked lower are 0, upper are 1; sum_active implies sum(x) = 1.
  QpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& c,
                 Constraint mode, Eigen::Ref<Eigen::VectorXd> x, WorkingSet& ws, int max_iterations,
                 bool same_hessian = false);

private:
  // What the step on the free variables is.
  enum class Step : std::uint8_t { none, newton, other };
  // Computes the step yf_ (and y_dep_) on the free variables; none when x is already stationary on them. `other` is a
  // step of a rank-deficient reduced problem: a zero-curvature direction (zero_curvature) or its basic solution.
  Step computeStep(double gradient_scale, bool& zero_curvature);
  // Factorizes the reduced Hessian of the free set from scratch, with pivoting; on full rank the free arrays are put
  // in pivot order and the factor is kept (factor_valid_). Returns the numerical rank.
  int factorFromScratch();
  // Appends free variable `variable` to the free arrays, and to the factor when it is valid.
  void appendFree(int variable, const double* column, double x, double g);
  // Removes the free arrays' entry `row` (and its factor row, a rank-1 update of the rows below it).
  void removeFree(int row);
  // Closes the free arrays over entry j (the factor is not touched).
  void eraseFreeEntry(int j);
  // The multiplier of sum(x) = 1 from the free variables' gradient (0 when the sum is not held).
  double sumMultiplier() const;
  // Makes the largest free variable the one that sum(x) = 1 eliminates (the factor is then invalid).
  void chooseDependent();
  // g = Q x - c exactly, over x's nonzeros (the free variables, and the upper bounds in box mode).
  void refreshGradient(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> x, Constraint mode,
                       const WorkingSet& ws);
  // Rebuilds the free arrays from a working set (the factor is then invalid, unless nothing is free).
  void loadFreeSet(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws);
  // Puts variable i on `bound` in ws, with its multiplier's coefficients.
  void setBound(WorkingSet& ws, int i, Bound bound);
  // True when the free arrays describe exactly the free set of `ws`.
  bool freeSetMatches(const WorkingSet& ws) const;
  // Writes the free arrays' x back into x.
  void storeFree(Eigen::Ref<Eigen::VectorXd> x) const;
  double kktResidual(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws, Constraint mode,
                     double gradient_scale) const;

  int n_ = 0;
  const double* q_ = nullptr; // the Hessian of the current solve, column-major with leading dimension ld_
  Eigen::Index ld_ = 0;
  double q_max_diagonal_ = 0.0; // its largest diagonal entry
  Eigen::VectorXd g_;           // Q x - c: exact at the end of a solve; during one, exact after each refresh

  // The free variables, kept contiguous so that every per-iteration loop runs over r_ consecutive entries: fv_[j] for
  // j < r_ (in factor order while the factor is valid) and, while sum(x) = 1 is held, the dependent variable dep_ that
  // it eliminates (p_dep = -sum p). Their x, gradient and step live in xf_, gf_, yf_ (x_dep_, g_dep_, y_dep_); the
  // gradient is current on them between refreshes. x itself is written back at refreshes and at the end.
  int r_ = 0;
  std::vector<int> fv_;
  std::vector<const double*> qcol_; // Q's column of fv_[j]
  Eigen::VectorXd xf_, gf_, yf_;
  int dep_ = -1;
  double x_dep_ = 0.0, g_dep_ = 0.0, y_dep_ = 0.0;

  // The full-rank Cholesky factor of the reduced Hessian on fv_ (lower triangle of H_, rows in fv_ order) with its
  // reciprocal pivots, kept across iterations and (with the same Q) across solves, so that adding or dropping one
  // variable costs O(r^2) instead of O(r^3). After a rank-deficient factorization H_ holds the pivoted factor instead.
  Eigen::MatrixXd H_;
  Eigen::VectorXd inverse_pivot_;
  Eigen::VectorXd work_; // workspace: the appended row, the removal's rotated column
  // z_ = L^-1 b, the Newton step's right-hand side b = -(g_F - g_dep) after the forward substitution, kept in step
  // with the factor (a Newton step scales it, a removal rotates it, an append adds one entry), so that a step costs
  // one back substitution. At a stationary point it is 0.
  Eigen::VectorXd z_;
  bool z_valid_ = false;
  bool factor_valid_ = false;
  int factor_updates_ = 0;       // updates since the last factorization from scratch
  double factor_max_diag_ = 0.0; // largest diagonal entry of the factored matrix (the rank tolerance's scale)
  std::vector<int> perm_;        // pivot order of the last pivoted Cholesky
  std::vector<int> order_int_;   // workspace for reordering the free arrays
  Eigen::VectorXd order_double_;
  std::vector<const double*> order_column_;

  // per variable, its multiplier lambda = sign g_i + mu_part mu + offset (see setBound), for a branch-free scan
  Eigen::VectorXd lambda_sign_, lambda_mu_, lambda_offset_;

  // the last solve's answer and linear term (g_ is exact there), for a warm start with the same Q
  Eigen::VectorXd x_last_, c_last_;
  std::vector<Bound> bounds_last_; // and its working set (the multiplier coefficients above describe it)
  bool sum_last_ = false;
  bool last_valid_ = false;
};

} // namespace solver
