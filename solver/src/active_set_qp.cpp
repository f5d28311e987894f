#include "solver/active_set_qp.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "pivoted_cholesky.h"

namespace solver {
namespace {

// A projected gradient below this (relative to the gradient scale) counts as stationary. Rounding in g = Qx - c
// is about n * eps * scale, so 1e-13 leaves headroom for n up to a few hundred while keeping KKT well below 1e-10.
constexpr double kStationaryTolerance = 1e-13;
// A multiplier more negative than this (relative) releases its constraint.
constexpr double kMultiplierTolerance = 1e-12;
// A pivot below this fraction of the largest diagonal is a zero-curvature direction.
constexpr double kPivotTolerance = 1e-12;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

WorkingSet WorkingSet::coldStart(int n) {
  WorkingSet ws;
  ws.bounds.assign(n, Bound::lower);
  ws.sum_active = false;
  return ws;
}

ActiveSetQp::ActiveSetQp(int n) { resize(n); }

void ActiveSetQp::resize(int n) {
  assert(n >= 0 && "problem size must be non-negative");
  n_ = n;
  g_.resize(n);
  p_.resize(n);
  H_.resize(n, n);
  rhs_.resize(n);
  tmp_.resize(n);
  free_.reserve(n);
  reduced_.reserve(n);
  perm_.resize(n);
}

bool ActiveSetQp::subproblemStep(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 const WorkingSet& ws, double gradient_scale, bool& zero_curvature) {
  zero_curvature = false;
  p_.setZero();
  free_.clear();
  for (int i = 0; i < n_; ++i)
    if (ws.bounds[i] == Bound::free) free_.push_back(i);
  const int m = static_cast<int>(free_.size());
  if (m == 0) return false;

  // stationary on the free variables already? (projected onto sum(p) = 0 when the sum constraint is held)
  double mean = 0.0;
  if (ws.sum_active) {
    for (int i : free_) mean += g_[i];
    mean /= m;
  }
  double projected = 0.0;
  for (int i : free_) projected = std::max(projected, std::abs(g_[i] - mean));
  if (projected <= kStationaryTolerance * gradient_scale) return false;

  // With sum(x) = 1 held, one free variable (the largest, for conditioning) depends on the others:
  // p_l = -sum(p_a), so the reduced Hessian is Z^T Q Z with Z = [I; -1^T].
  int dependent = -1;
  reduced_.clear();
  if (ws.sum_active) {
    dependent = free_[0];
    for (int i : free_)
      if (x[i] > x[dependent]) dependent = i;
    for (int i : free_)
      if (i != dependent) reduced_.push_back(i);
  } else {
    reduced_ = free_;
  }
  const int r = static_cast<int>(reduced_.size());
  if (r == 0) return false;

  auto H = H_.topLeftCorner(r, r);
  auto b = rhs_.head(r);
  for (int a = 0; a < r; ++a) {
    const int ia = reduced_[a];
    for (int bb = a; bb < r; ++bb) {
      const int ib = reduced_[bb];
      double h = Q(ia, ib);
      if (dependent >= 0) h += Q(dependent, dependent) - Q(ia, dependent) - Q(dependent, ib);
      H(bb, a) = h;  // lower triangle
    }
    b[a] = -(g_[ia] - (dependent >= 0 ? g_[dependent] : 0.0));
  }

  const int rank = detail::pivotedCholesky(H, perm_, kPivotTolerance);
  // work in pivoted order: z = P b
  auto z = tmp_.head(r);
  for (int j = 0; j < r; ++j) z[j] = b[perm_[j]];
  auto L11 = H.topLeftCorner(rank, rank).triangularView<Eigen::Lower>();
  // forward solve L11 y1 = z1
  L11.solveInPlace(z.head(rank));
  // d = z2 - L21 y1: the gradient's component in the null space of the reduced Hessian (sign: descent)
  const int null_dim = r - rank;
  double null_gradient = 0.0;
  if (null_dim > 0) {
    z.tail(null_dim).noalias() -= H.bottomLeftCorner(null_dim, rank) * z.head(rank);
    null_gradient = z.tail(null_dim).cwiseAbs().maxCoeff();
  }
  if (null_dim > 0 && null_gradient > kStationaryTolerance * gradient_scale) {
    // A descent direction of zero curvature: y = [-L11^-T L21^T d; d]. The feasible set is bounded, so
    // following it reaches a constraint.
    zero_curvature = true;
    z.head(rank).noalias() = -H.bottomLeftCorner(null_dim, rank).transpose() * z.tail(null_dim);
    L11.transpose().solveInPlace(z.head(rank));
  } else {
    // The basic solution: H11 y1 = z1, y2 = 0. It is a minimizer of the reduced problem.
    L11.transpose().solveInPlace(z.head(rank));
    z.tail(null_dim).setZero();
  }
  for (int j = 0; j < r; ++j) p_[reduced_[perm_[j]]] = z[j];
  if (dependent >= 0) {
    double sum = 0.0;
    for (int i : reduced_) sum += p_[i];
    p_[dependent] = -sum;
  }
  return true;
}

double ActiveSetQp::kktResidual(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws, Constraint mode,
                                double gradient_scale) const {
  double mu = 0.0;
  int free_count = 0;
  for (int i = 0; i < n_; ++i)
    if (ws.bounds[i] == Bound::free) {
      mu -= g_[i];
      ++free_count;
    }
  mu = (ws.sum_active && free_count > 0) ? mu / free_count : 0.0;
  double stationarity = 0.0, dual = 0.0, primal = 0.0, sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    sum += x[i];
    primal = std::max(primal, -x[i]);
    if (mode == Constraint::box) primal = std::max(primal, x[i] - 1.0);
    switch (ws.bounds[i]) {
      case Bound::free: stationarity = std::max(stationarity, std::abs(g_[i] + mu)); break;
      case Bound::lower: dual = std::max(dual, -(g_[i] + mu)); break;
      case Bound::upper: dual = std::max(dual, g_[i]); break;
    }
  }
  if (mode == Constraint::simplex) {
    primal = std::max(primal, sum - 1.0);
    if (ws.sum_active) dual = std::max(dual, -mu);
  }
  return std::max({stationarity / gradient_scale, dual / gradient_scale, primal});
}

QpResult ActiveSetQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& c,
                            Constraint mode, Eigen::Ref<Eigen::VectorXd> x, WorkingSet& ws, int max_iterations) {
  assert(Q.rows() == n_ && Q.cols() == n_ && "Q must be n by n (call resize first)");
  assert(c.size() == n_ && x.size() == n_ && "c and x must have n entries");
  assert(static_cast<int>(ws.bounds.size()) == n_ && "working set must cover every variable");
  assert(max_iterations > 0 && "max_iterations must be positive");
  assert((mode == Constraint::simplex || !ws.sum_active) && "the sum constraint exists only in simplex mode");

  QpResult result;
  // The gradient scale: the size of Q's entries (for PSD Q, |Q_ij| <= max diag) and of c.
  double gradient_scale = std::numeric_limits<double>::min();
  for (int i = 0; i < n_; ++i) gradient_scale = std::max({gradient_scale, Q(i, i), std::abs(c[i])});
  g_.noalias() = Q * x;
  g_ -= c;

  while (result.iterations < max_iterations) {
    bool zero_curvature = false;
    if (!subproblemStep(Q, x, ws, gradient_scale, zero_curvature)) {
      // Stationary on the working set. Refresh g exactly before trusting the multipliers.
      g_.noalias() = Q * x;
      g_ -= c;
      if (subproblemStep(Q, x, ws, gradient_scale, zero_curvature)) continue;  // drift: take the step
      double mu = 0.0;
      int free_count = 0;
      for (int i = 0; i < n_; ++i)
        if (ws.bounds[i] == Bound::free) {
          mu -= g_[i];
          ++free_count;
        }
      mu = (ws.sum_active && free_count > 0) ? mu / free_count : 0.0;
      // release the constraint with the most negative multiplier (lowest index on ties, the sum last)
      int release = -1;
      bool release_sum = false;
      double most_negative = -kMultiplierTolerance * gradient_scale;
      for (int i = 0; i < n_; ++i) {
        double lambda = kInfinity;
        if (ws.bounds[i] == Bound::lower) lambda = g_[i] + mu;
        if (ws.bounds[i] == Bound::upper) lambda = -g_[i];
        if (lambda < most_negative) {
          most_negative = lambda;
          release = i;
        }
      }
      if (ws.sum_active && mu < most_negative) {
        release = -1;
        release_sum = true;
      }
      if (release < 0 && !release_sum) {
        result.converged = true;
        break;
      }
      if (release_sum)
        ws.sum_active = false;
      else
        ws.bounds[release] = Bound::free;
      ++result.iterations;
      continue;
    }

    // Step length: the largest alpha in (0, 1] (or the curvature minimum on a zero-curvature direction) that
    // keeps x feasible; the first constraint it hits joins the working set.
    double alpha = 1.0;
    if (zero_curvature) {
      double slope = 0.0, curvature = 0.0;
      for (int i : free_) slope += g_[i] * p_[i];
      for (int i : free_) {
        double qp = 0.0;
        for (int j : free_) qp += Q(i, j) * p_[j];
        curvature += p_[i] * qp;
      }
      alpha = (curvature > 0.0 && slope < 0.0) ? -slope / curvature : kInfinity;
    }
    int blocking = -1;
    Bound blocking_bound = Bound::free;
    bool blocking_sum = false;
    double x_sum = 0.0, p_sum = 0.0;
    for (int i : free_) {
      if (p_[i] < 0.0) {
        const double a = x[i] / -p_[i];
        if (a < alpha) {
          alpha = a;
          blocking = i;
          blocking_bound = Bound::lower;
        }
      } else if (mode == Constraint::box && p_[i] > 0.0) {
        const double a = (1.0 - x[i]) / p_[i];
        if (a < alpha) {
          alpha = a;
          blocking = i;
          blocking_bound = Bound::upper;
        }
      }
      p_sum += p_[i];
    }
    if (mode == Constraint::simplex && !ws.sum_active) {
      for (int i = 0; i < n_; ++i) x_sum += x[i];
      if (p_sum > 0.0) {
        const double a = std::max(0.0, 1.0 - x_sum) / p_sum;
        if (a < alpha) {
          alpha = a;
          blocking = -1;
          blocking_sum = true;
        }
      }
    }
    if (!std::isfinite(alpha)) alpha = 0.0;  // no curvature and no constraint ahead: only possible for p ~ 0
    alpha = std::max(alpha, 0.0);
    for (int i : free_) x[i] += alpha * p_[i];
    for (int j : free_) {
      const double step = alpha * p_[j];
      if (step == 0.0) continue;
      g_.noalias() += step * Q.col(j);
    }
    if (blocking >= 0) {
      x[blocking] = blocking_bound == Bound::lower ? 0.0 : 1.0;
      ws.bounds[blocking] = blocking_bound;
    } else if (blocking_sum) {
      ws.sum_active = true;
    }
    ++result.iterations;
  }
  result.kkt_residual = kktResidual(x, ws, mode, gradient_scale);
  return result;
}

}  // namespace solver
