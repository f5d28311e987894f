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
// A variable the step moves to within this of a bound is put on the bound (weights live in [0, 1]).
constexpr double kBoundSnap = 1e-14;
// Factor updates between factorizations from scratch (each update adds rounding of order eps * cond).
constexpr int kMaxFactorUpdates = 48;

// g += a Q.col(i) + b Q.col(j) in one pass over g (the step's gradient update is a few such column pairs).
void addTwoColumns(const Eigen::Ref<const Eigen::MatrixXd>& Q, int i, double a, int j, double b, double* g) {
  const double* qi = Q.data() + i * Q.outerStride();
  const double* qj = Q.data() + j * Q.outerStride();
  const Eigen::Index n = Q.rows();
  for (Eigen::Index r = 0; r < n; ++r) g[r] += a * qi[r] + b * qj[r];
}

void addColumn(const Eigen::Ref<const Eigen::MatrixXd>& Q, int i, double a, double* g) {
  const double* qi = Q.data() + i * Q.outerStride();
  const Eigen::Index n = Q.rows();
  for (Eigen::Index r = 0; r < n; ++r) g[r] += a * qi[r];
}

// g = Q x - c, summing only the columns of Q where x is nonzero: most weights sit at their lower bound 0, so this is
// a few columns instead of a full n by n product. (The nonzeros are listed first, without branching on x: which
// weights are zero is data, not a pattern the branch predictor could learn.)
void exactGradient(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& c,
                   const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& g, std::vector<int>& nonzero) {
  const int n = static_cast<int>(x.size());
  nonzero.resize(n);
  int count = 0;
  for (int j = 0; j < n; ++j) {
    nonzero[count] = j;
    count += x[j] != 0.0;
  }
  g = -c;
  int k = 0;
  for (; k + 1 < count; k += 2)
    addTwoColumns(Q, nonzero[k], x[nonzero[k]], nonzero[k + 1], x[nonzero[k + 1]], g.data());
  if (k < count) addColumn(Q, nonzero[k], x[nonzero[k]], g.data());
}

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
  factor_vars_.resize(n);
  factor_slot_.assign(n, -1);
  nonzero_.resize(n);
  x_last_.resize(n);
  c_last_.resize(n);
  last_valid_ = false;
  factor_valid_ = false;
}

bool ActiveSetQp::subproblemStep(const Eigen::Ref<const Eigen::MatrixXd>& Q, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 const WorkingSet& ws, double gradient_scale, bool& zero_curvature) {
  zero_curvature = false;
  // (p_ is set on every free variable below and read nowhere else)
  const int m = static_cast<int>(free_.size());
  if (m == 0) return false;

  // stationary on the free variables already? With the sum held, the spread max g_F - min g_F bounds the projected
  // gradient max |g_i - mean g_F| (and is at most twice it), so testing it is safe and takes one pass.
  double g_max = -kInfinity, g_min = kInfinity;
  for (int i : free_) {
    g_max = std::max(g_max, g_[i]);
    g_min = std::min(g_min, g_[i]);
  }
  const double projected = ws.sum_active ? g_max - g_min : std::max(g_max, -g_min);
  if (projected <= kStationaryTolerance * gradient_scale) return false;

  // With sum(x) = 1 held, one free variable depends on the others: p_l = -sum(p_a), so the reduced Hessian is
  // Z^T Q Z with Z = [I; -1^T]. It is the largest free variable (for conditioning), or the one the cached factor
  // was built for while it stays free (so the factor can be updated).
  int dependent = -1;
  reduced_.clear();
  if (ws.sum_active) {
    if (factor_valid_ && factor_dependent_ >= 0 && ws.bounds[factor_dependent_] == Bound::free) {
      dependent = factor_dependent_;
    } else {
      dependent = free_[0];
      for (int i : free_)
        if (x[i] > x[dependent]) dependent = i;
    }
    for (int i : free_)
      if (i != dependent) reduced_.push_back(i);
  } else {
    reduced_ = free_;
  }
  const int r = static_cast<int>(reduced_.size());
  if (r == 0) return false;

  // the factor of the reduced Hessian: updated when one variable joined or left, otherwise from scratch
  int rank = r;
  if (!(factor_valid_ && factor_dependent_ == dependent && updateFactor(Q, ws, dependent))) {
    auto H = H_.topLeftCorner(r, r);
    double max_diag = 0.0;
    for (int a = 0; a < r; ++a) {
      const int ia = reduced_[a];
      for (int bb = a; bb < r; ++bb) {
        const int ib = reduced_[bb];
        double h = Q(ia, ib);
        if (dependent >= 0) h += Q(dependent, dependent) - Q(ia, dependent) - Q(dependent, ib);
        H(bb, a) = h;  // lower triangle
      }
      max_diag = std::max(max_diag, H(a, a));
    }
    rank = detail::pivotedCholesky(H, perm_, kPivotTolerance);
    factor_valid_ = rank == r;
    if (factor_valid_) {
      factor_size_ = r;
      factor_dependent_ = dependent;
      factor_updates_ = 0;
      factor_max_diag_ = max_diag;
      for (int j = 0; j < r; ++j) {
        factor_vars_[j] = reduced_[perm_[j]];
        factor_slot_[factor_vars_[j]] = j;
      }
    }
  }
  const double g_dependent = dependent >= 0 ? g_[dependent] : 0.0;
  step_dependent_ = dependent;
  step_newton_ = rank == r;

  if (rank == r) {
    // Full rank: the Newton step H y = -(g_a - g_l), by a forward and a back substitution with L (factor order).
    // (the reciprocal pivots first: independent divisions, off the substitutions' dependency chains)
    const double* L = H_.data();
    const Eigen::Index ld = H_.outerStride();
    double* z = tmp_.data();
    double* inverse = rhs_.data();
    for (int k = 0; k < r; ++k) inverse[k] = 1.0 / L[k + k * ld];
    for (int j = 0; j < r; ++j) z[j] = -(g_[factor_vars_[j]] - g_dependent);
    for (int k = 0; k < r; ++k) {
      const double* column = L + k * ld;
      const double zk = z[k] *= inverse[k];
      for (int i = k + 1; i < r; ++i) z[i] -= column[i] * zk;
    }
    for (int k = r - 1; k >= 0; --k) {
      const double* column = L + k * ld;
      double sum = z[k];
      for (int i = k + 1; i < r; ++i) sum -= column[i] * z[i];
      z[k] = sum * inverse[k];
    }
    for (int j = 0; j < r; ++j) p_[factor_vars_[j]] = z[j];
  } else {
    // Rank deficient (only from a factorization from scratch, in pivoted order): work with z = P b.
    auto H = H_.topLeftCorner(r, r);
    auto z = tmp_.head(r);
    for (int j = 0; j < r; ++j) z[j] = -(g_[reduced_[perm_[j]]] - g_dependent);
    auto L11 = H.topLeftCorner(rank, rank).triangularView<Eigen::Lower>();
    // forward solve L11 y1 = z1
    L11.solveInPlace(z.head(rank));
    // d = z2 - L21 y1: the gradient's component in the null space of the reduced Hessian (sign: descent)
    const int null_dim = r - rank;
    z.tail(null_dim).noalias() -= H.bottomLeftCorner(null_dim, rank) * z.head(rank);
    const double null_gradient = z.tail(null_dim).cwiseAbs().maxCoeff();
    if (null_gradient > kStationaryTolerance * gradient_scale) {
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
  }
  if (dependent >= 0) {
    double sum = 0.0;
    for (int i : reduced_) sum += p_[i];
    p_[dependent] = -sum;
  }
  return true;
}

bool ActiveSetQp::updateFactor(const Eigen::Ref<const Eigen::MatrixXd>& Q, const WorkingSet& ws, int dependent) {
  // refactorize from scratch now and then, so that rounding in the updates cannot build up
  if (factor_updates_ >= kMaxFactorUpdates) return false;
  const int r = static_cast<int>(reduced_.size());
  int kept = 0, added = -1;
  for (int i : reduced_) {
    if (factor_slot_[i] >= 0 && factor_slot_[i] < factor_size_ && factor_vars_[factor_slot_[i]] == i) {
      ++kept;
    } else {
      added = i;
    }
  }
  if (kept == factor_size_ && r == factor_size_) return true;  // the same set (a step after a drift check)
  if (kept == factor_size_ && r == factor_size_ + 1) {
    if (!appendToFactor(Q, dependent, added)) return false;
    ++factor_updates_;
    return true;
  }
  if (kept == r && r == factor_size_ - 1) {
    // the variable that left is the factor row whose variable is no longer free
    for (int row = 0; row < factor_size_; ++row)
      if (ws.bounds[factor_vars_[row]] != Bound::free) {
        removeFromFactor(row);
        ++factor_updates_;
        return true;
      }
  }
  return false;
}

bool ActiveSetQp::appendToFactor(const Eigen::Ref<const Eigen::MatrixXd>& Q, int dependent, int variable) {
  const int s = factor_size_;
  double* L = H_.data();
  const Eigen::Index ld = H_.outerStride();
  // the new row of the reduced Hessian, H(variable, factor_vars_), and its diagonal entry
  auto entry = [&](int a, int b) {
    double h = Q(a, b);
    if (dependent >= 0) h += Q(dependent, dependent) - Q(a, dependent) - Q(dependent, b);
    return h;
  };
  double* w = tmp_.data();
  for (int i = 0; i < s; ++i) w[i] = entry(factor_vars_[i], variable);
  const double diagonal = entry(variable, variable);
  // w = L^-1 h (column-oriented forward substitution), then the new pivot d = h_jj - w^T w
  for (int k = 0; k < s; ++k) {
    const double* column = L + k * ld;
    const double wk = w[k] /= column[k];
    for (int i = k + 1; i < s; ++i) w[i] -= column[i] * wk;
  }
  double d = diagonal;
  for (int i = 0; i < s; ++i) d -= w[i] * w[i];
  const double max_diag = std::max(factor_max_diag_, diagonal);
  if (!(d > kPivotTolerance * max_diag)) return false;  // (nearly) dependent: the caller refactorizes with pivoting
  for (int i = 0; i < s; ++i) L[s + i * ld] = w[i];
  L[s + s * ld] = std::sqrt(d);
  factor_vars_[s] = variable;
  factor_slot_[variable] = s;
  factor_size_ = s + 1;
  factor_max_diag_ = max_diag;
  return true;
}

void ActiveSetQp::removeFromFactor(int row) {
  const int s = factor_size_;
  double* L = H_.data();
  const Eigen::Index ld = H_.outerStride();
  auto at = [&](int i, int j) -> double& { return L[i + j * ld]; };
  // Dropping row/column `row` of H = L L^T leaves the rows below it with L22 L22^T + v v^T, v = L(row+1:, row):
  // a rank-1 update (never a downdate, so always stable), done with plane rotations.
  double* v = tmp_.data();
  for (int i = row + 1; i < s; ++i) v[i] = at(i, row);
  for (int k = row + 1; k < s; ++k) {
    const double lkk = at(k, k), vk = v[k];
    const double radius = std::sqrt(lkk * lkk + vk * vk);
    const double inverse = 1.0 / lkk;
    const double cosine = radius * inverse, sine = vk * inverse, inverse_cosine = lkk / radius;
    at(k, k) = radius;
    for (int i = k + 1; i < s; ++i) {
      const double lik = (at(i, k) + sine * v[i]) * inverse_cosine;
      v[i] = cosine * v[i] - sine * lik;
      at(i, k) = lik;
    }
  }
  // close the gap: rows below `row` move up one, columns right of it move left one (lower triangle only)
  for (int j = 0; j < row; ++j)
    for (int i = row + 1; i < s; ++i) at(i - 1, j) = at(i, j);
  for (int j = row + 1; j < s; ++j)
    for (int i = j; i < s; ++i) at(i - 1, j - 1) = at(i, j);
  factor_slot_[factor_vars_[row]] = -1;
  for (int j = row + 1; j < s; ++j) {
    factor_vars_[j - 1] = factor_vars_[j];
    factor_slot_[factor_vars_[j - 1]] = j - 1;
  }
  factor_size_ = s - 1;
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
                            Constraint mode, Eigen::Ref<Eigen::VectorXd> x, WorkingSet& ws, int max_iterations,
                            bool same_hessian) {
  assert(Q.rows() == n_ && Q.cols() == n_ && "Q must be n by n (call resize first)");
  assert(c.size() == n_ && x.size() == n_ && "c and x must have n entries");
  assert(static_cast<int>(ws.bounds.size()) == n_ && "working set must cover every variable");
  assert(max_iterations > 0 && "max_iterations must be positive");
  assert((mode == Constraint::simplex || !ws.sum_active) && "the sum constraint exists only in simplex mode");

  QpResult result;
  // The factor left by the last solve belongs to its final free set; the warm start usually begins there, so with the
  // same Q it is updated instead of recomputed (updateFactor checks which variables it covers).
  if (!same_hessian) factor_valid_ = false;
  // The gradient scale: the size of Q's entries (for PSD Q, |Q_ij| <= max diag) and of c.
  double gradient_scale = std::numeric_limits<double>::min();
  for (int i = 0; i < n_; ++i) gradient_scale = std::max({gradient_scale, Q(i, i), std::abs(c[i])});
  // the free list, kept in increasing order from here on
  free_.resize(n_);
  int free_count = 0;
  for (int i = 0; i < n_; ++i) {
    free_[free_count] = i;
    free_count += ws.bounds[i] == Bound::free;
  }
  free_.resize(free_count);
  // g_ is exact on every variable at the start and after each refresh. A step updates only its free entries (the
  // next step needs only those, at O(r^2) instead of O(n r)); the bounds' entries, which the multipliers need, are
  // refreshed exactly at each stationary point, which also keeps rounding in the step-by-step updates from building up.
  // (warm-started at the last solve's answer with the same Q, the gradient there is the last one shifted by the change
  // in c: O(n) instead of a product with Q)
  if (same_hessian && last_valid_ && x == x_last_) {
    g_ += c_last_ - c;
  } else {
    exactGradient(Q, c, x, g_, nonzero_);
  }
  bool g_exact = true;

  // The constraint with the most negative multiplier (lowest index on ties; the sum wins ties, which arise when a
  // variable's column of Q and its c are zero and its multiplier is exactly the sum's), or none.
  int release = -1;
  bool release_sum = false;
  auto chooseRelease = [&] {
    double mu = 0.0;
    for (int i : free_) mu -= g_[i];
    mu = (ws.sum_active && !free_.empty()) ? mu / static_cast<double>(free_.size()) : 0.0;
    release = -1;
    release_sum = false;
    double most_negative = -kMultiplierTolerance * gradient_scale;
    for (int i = 0; i < n_; ++i) {
      // (selects rather than branches: the bounds' pattern is data)
      const Bound bound = ws.bounds[i];
      const double at_bound = bound == Bound::lower ? g_[i] + mu : -g_[i];
      const double lambda = bound == Bound::free ? kInfinity : at_bound;
      if (lambda < most_negative) {
        most_negative = lambda;
        release = i;
      }
    }
    if (ws.sum_active && mu <= most_negative) {
      release = -1;
      release_sum = true;
    }
  };
  auto removeFree = [&](int variable) { free_.erase(std::find(free_.begin(), free_.end(), variable)); };

  while (result.iterations < max_iterations) {
    bool zero_curvature = false;
    bool step = subproblemStep(Q, x, ws, gradient_scale, zero_curvature);
    if (!step && !g_exact) {
      // Stationary by the step-by-step gradient: refresh it exactly (the multipliers need the bounds' entries) and
      // check again; a step here corrects drift.
      exactGradient(Q, c, x, g_, nonzero_);
      g_exact = true;
      step = subproblemStep(Q, x, ws, gradient_scale, zero_curvature);
    }
    if (!step) {
      chooseRelease();
      if (release < 0 && !release_sum) {
        result.converged = true;
        break;
      }
      if (release_sum) {
        ws.sum_active = false;
      } else {
        ws.bounds[release] = Bound::free;
        free_.insert(std::upper_bound(free_.begin(), free_.end(), release), release);
      }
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
    const double upper = mode == Constraint::box ? 1.0 : kInfinity;
    for (int i : free_) {
      // the distance to the bound p_i points at, over |p_i| (selects: the signs of p are data)
      const double pi = p_[i];
      const double room = pi < 0.0 ? x[i] : upper - x[i];
      const double a = pi == 0.0 ? kInfinity : room / std::abs(pi);
      if (a < alpha) {
        alpha = a;
        blocking = i;
      }
      x_sum += x[i];
      p_sum += pi;
    }
    if (blocking >= 0) blocking_bound = p_[blocking] < 0.0 ? Bound::lower : Bound::upper;
    if (mode == Constraint::simplex && !ws.sum_active && p_sum > 0.0) {
      // (the simplex has no upper bounds and its lower bounds sit at 0, so sum(x) is the free variables' sum)
      const double a = std::max(0.0, 1.0 - x_sum) / p_sum;
      if (a < alpha) {
        alpha = a;
        blocking = -1;
        blocking_sum = true;
      }
    }
    if (!std::isfinite(alpha)) alpha = 0.0;  // no curvature and no constraint ahead: only possible for p ~ 0
    alpha = std::max(alpha, 0.0);
    // x += alpha p, and the free gradient along: a Newton step removes the fraction alpha of the reduced gradient
    // Z^T g_F (Z^T Q_FF Z y = -Z^T g_F), so g_F needs no product with Q. g_F is then exact only up to a multiple of
    // 1 when the sum is held, which nothing reads before the next refresh (steps see Z^T g_F, the multipliers are
    // taken after a refresh). Other steps update g_F += alpha Q_FF p_F.
    if (alpha != 0.0) {
      g_exact = false;
      for (int j : free_) x[j] += alpha * p_[j];
      if (step_newton_) {
        const double g_dependent = step_dependent_ >= 0 ? g_[step_dependent_] : 0.0, keep = 1.0 - alpha;
        for (int i : free_) g_[i] = g_dependent + keep * (g_[i] - g_dependent);
      } else {
        for (int j : free_) {
          const double* qj = Q.data() + j * Q.outerStride();
          const double dj = alpha * p_[j];
          for (int i : free_) g_[i] += dj * qj[i];
        }
      }
    }
    // A variable the step drove to within kBoundSnap of a bound (but not past the blocking one) joins the working
    // set there too: a Newton step whose minimizer lies on a bound lands on it only up to rounding, and a weight
    // left free at 1e-17 would stay in every later factorization (and frame, through the warm start).
    // (the blocking variable goes onto its bound the same way, exactly)
    int removed = 0;
    for (int i : free_) {
      Bound snap = Bound::free;
      if (i == blocking) {
        snap = blocking_bound;
      } else {
        if (p_[i] < 0.0 && x[i] < kBoundSnap) snap = Bound::lower;
        if (mode == Constraint::box && p_[i] > 0.0 && x[i] > 1.0 - kBoundSnap) snap = Bound::upper;
      }
      if (snap == Bound::free) continue;
      const double target = snap == Bound::lower ? 0.0 : 1.0;
      const double delta = target - x[i];
      if (delta != 0.0) {
        const double* qi = Q.data() + i * Q.outerStride();
        for (int j : free_) g_[j] += delta * qi[j];
        g_exact = false;
      }
      x[i] = target;
      ws.bounds[i] = snap;
      ++removed;
    }
    if (removed == 1 && blocking >= 0) {
      removeFree(blocking);
    } else if (removed > 0) {
      free_.erase(std::remove_if(free_.begin(), free_.end(), [&](int i) { return ws.bounds[i] != Bound::free; }),
                  free_.end());
    }
    if (blocking_sum) ws.sum_active = true;
    ++result.iterations;
  }
  if (!g_exact) exactGradient(Q, c, x, g_, nonzero_);  // (iteration limit) the reported residual and gradient are exact
  result.kkt_residual = kktResidual(x, ws, mode, gradient_scale);
  x_last_ = x;
  c_last_ = c;
  last_valid_ = true;
  return result;
}

}  // namespace solver
