#pragma once
// An exact primal active-set method for the small dense QP behind every blendshape solve.
//
//   min_x  x^T Q x - 2 c^T x
//   s.t.   x >= 0 and, by mode,  sum(x) <= 1   (Constraint::simplex)
//                           or  x <= 1         (Constraint::box)
//
// Q (n by n, both triangles stored) is symmetric positive semi-definite; it may be singular (duplicate poses, a region that sees few
// markers). The feasible set is bounded, so a minimizer always exists; when it is not unique the method returns
// one deterministically. Each iteration solves the equality-constrained subproblem on the free variables with a
// Cholesky factorization of the reduced Hessian: updated in O(r^2) when one variable joins or leaves the free set,
// recomputed with diagonal pivoting (which detects rank) otherwise; directions of zero curvature are followed to the
// next constraint. A variable that a step leaves within 1e-14 of a bound is put on that bound. Between stationary
// points only the free part of the gradient is kept (rescaled after each Newton step); it is recomputed exactly over
// x's nonzeros wherever multipliers are read, and when `solve` returns.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solver/settings.h"

namespace solver {

// Where each variable sits in the working set.
enum class Bound : std::uint8_t { free, lower, upper };

// The working set: which bounds are held active, and (simplex only) whether sum(x) = 1 is held active.
struct WorkingSet {
  std::vector<Bound> bounds;  // #n
  bool sum_active = false;

  // The working set of x = 0 (every lower bound active): the cold start.
  static WorkingSet coldStart(int n);
};

struct QpResult {
  bool converged = false;
  int iterations = 0;
  double kkt_residual = 0.0;  // max violation of stationarity, dual feasibility and complementarity, relative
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
  //                since the last resize): its cached factorization is then reused
  // @return convergence flag, iterations and the relative KKT residual at the returned x.
  // Preconditions: x feasible; variables marked lower are 0, upper are 1; sum_active implies sum(x) = 1.
  QpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& c,
                 Constraint mode, Eigen::Ref<Eigen::VectorXd> x, WorkingSet& ws, int max_iterations,
                 bool same_hessian = false);

 private:
  // Computes the step p on the free variables; returns false when x is already stationary on them.
  bool subproblemStep(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& x,
                      const WorkingSet& ws, double gradient_scale, bool& zero_curvature);
  double kktResidual(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws, Constraint mode,
                     double gradient_scale) const;
  // Brings the cached factor to the reduced set reduced_ (eliminated variable `dependent`) when it differs from the
  // cached one by at most one variable; false when it cannot (then the caller refactorizes from scratch).
  bool updateFactor(const Eigen::Ref<const Eigen::MatrixXd>& Q, const WorkingSet& ws, int dependent);
  // Appends `variable` as the factor's last row; false (factor untouched) when its pivot is below the rank tolerance.
  bool appendToFactor(const Eigen::Ref<const Eigen::MatrixXd>& Q, int dependent, int variable);
  // Drops factor row `row` (a rank-1 update of the rows below it).
  void removeFromFactor(int row);

  int n_ = 0;
  Eigen::VectorXd g_;        // Q x - c: exact at the end of a solve; during one, current on the free variables
  Eigen::VectorXd p_;        // step, full length (set on the free variables only)
  Eigen::MatrixXd H_;        // reduced Hessian workspace, factorized in place
  Eigen::VectorXd rhs_;      // workspace (reciprocal pivots of the factor)
  Eigen::VectorXd tmp_;
  std::vector<int> free_;    // indices of free variables, increasing (kept in step with the working set by solve)
  std::vector<int> reduced_; // free variables that stay independent in the reduced problem
  bool step_newton_ = false; // the last step is the reduced problem's Newton step (full rank)
  int step_dependent_ = -1;  // the variable the last step eliminated through sum(p) = 0, or -1
  std::vector<int> perm_;    // pivot order of the pivoted Cholesky
  std::vector<int> nonzero_; // workspace: the indices of x's nonzeros
  // the last solve's answer and linear term (g_ is exact there), for a warm start with the same Q
  Eigen::VectorXd x_last_, c_last_;
  bool last_valid_ = false;
  // The full-rank Cholesky factor of the last reduced Hessian, kept in H_ (lower triangle, rows in factor order)
  // between the iterations of one solve, so that adding or dropping one variable costs O(r^2) instead of O(r^3).
  bool factor_valid_ = false;
  int factor_size_ = 0;
  int factor_dependent_ = -1;     // the variable eliminated through sum(p) = 0, -1 when the sum is not held
  int factor_updates_ = 0;        // updates since the last factorization from scratch
  double factor_max_diag_ = 0.0;  // largest diagonal entry of the factored matrix (the rank tolerance's scale)
  std::vector<int> factor_vars_;  // #factor_size_: the variable of each factor row
  std::vector<int> factor_slot_;  // #n: the factor row of each variable, or -1
};

}  // namespace solver
