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

} // namespace

WorkingSet WorkingSet::coldStart(int n) {
  WorkingSet ws;
  ws.bounds.assign(n, Bound::lower);
  ws.sum_active = false;
  return ws;
}

ActiveSetQp::ActiveSetQp(int n) {
  resize(n);
}

void ActiveSetQp::resize(int n) {
  assert(n >= 0 && "problem size must be non-negative");
  n_ = n;
  g_.resize(n);
  fv_.resize(n);
  qcol_.resize(n);
  xf_.resize(n);
  gf_.resize(n);
  yf_.resize(n);
  H_.resize(n, n);
  inverse_pivot_.resize(n);
  work_.resize(n);
  z_.resize(n);
  perm_.resize(n);
  order_int_.resize(n);
  order_double_.resize(n);
  order_column_.resize(n);
  x_last_.resize(n);
  c_last_.resize(n);
  bounds_last_.resize(n);
  lambda_sign_.resize(n);
  lambda_mu_.resize(n);
  lambda_offset_.resize(n);
  r_ = 0;
  dep_ = -1;
  q_ = nullptr; // (nothing cached belongs to the new size)
  last_valid_ = false;
  factor_valid_ = false;
  z_valid_ = false;
}

void ActiveSetQp::setBound(WorkingSet& ws, int i, Bound bound) {
  ws.bounds[i] = bound;
  // the multiplier of a bound is lambda = sign g_i + mu_part mu + offset: g_i + mu at a lower bound (the sum's mu
  // is 0 when it is not held), -g_i at an upper bound, and +inf (never released) for a free variable
  lambda_sign_[i] = bound == Bound::lower ? 1.0 : bound == Bound::upper ? -1.0 : 0.0;
  lambda_mu_[i] = bound == Bound::lower ? 1.0 : 0.0;
  lambda_offset_[i] = bound == Bound::free ? kInfinity : 0.0;
}

void ActiveSetQp::loadFreeSet(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws) {
  r_ = 0;
  dep_ = -1;
  for (int i = 0; i < n_; ++i) {
    if (ws.bounds[i] != Bound::free) continue;
    fv_[r_] = i;
    qcol_[r_] = q_ + i * ld_;
    xf_[r_] = x[i];
    ++r_;
  }
  if (ws.sum_active && r_ > 0) chooseDependent();
  // an empty factor is a valid one: variables are then appended one at a time
  factor_valid_ = r_ == 0;
  z_valid_ = false;
  factor_updates_ = 0;
  factor_max_diag_ = 0.0;
}

bool ActiveSetQp::freeSetMatches(const WorkingSet& ws) const {
  if (ws.sum_active != (dep_ >= 0)) return false;
  if (dep_ >= 0 && ws.bounds[dep_] != Bound::free) return false;
  for (int j = 0; j < r_; ++j)
    if (ws.bounds[fv_[j]] != Bound::free) return false;
  const int free_count = static_cast<int>(std::count(ws.bounds.begin(), ws.bounds.end(), Bound::free));
  return free_count == r_ + (dep_ >= 0 ? 1 : 0);
}

void ActiveSetQp::storeFree(Eigen::Ref<Eigen::VectorXd> x) const {
  for (int j = 0; j < r_; ++j)
    x[fv_[j]] = xf_[j];
  if (dep_ >= 0) x[dep_] = x_dep_;
}

void ActiveSetQp::chooseDependent() {
  // the largest free variable (for conditioning: its weight is farthest from its bound); ties: the lowest index
  int best = -1;
  double best_x = -kInfinity;
  int best_index = n_;
  for (int j = 0; j < r_; ++j)
    if (xf_[j] > best_x || (xf_[j] == best_x && fv_[j] < best_index)) {
      best = j;
      best_x = xf_[j];
      best_index = fv_[j];
    }
  if (dep_ >= 0 && (x_dep_ > best_x || (x_dep_ == best_x && dep_ < best_index))) return;
  const int old = dep_;
  const double old_x = x_dep_, old_g = g_dep_;
  dep_ = fv_[best];
  x_dep_ = xf_[best];
  g_dep_ = gf_[best];
  if (old >= 0) {
    // the old dependent takes the chosen one's slot
    fv_[best] = old;
    qcol_[best] = q_ + old * ld_;
    xf_[best] = old_x;
    gf_[best] = old_g;
  } else {
    eraseFreeEntry(best);
  }
  factor_valid_ = false;
  z_valid_ = false;
}

void ActiveSetQp::refreshGradient(const Eigen::Ref<const Eigen::VectorXd>& c, Eigen::Ref<Eigen::VectorXd> x,
                                  Constraint mode, const WorkingSet& ws) {
  storeFree(x);
  // g = -c + sum over x's nonzeros of x_j Q(:, j): the free variables' columns (two per pass over g), the dependent
  // variable's and, in box mode, those of the variables at their upper bound
  double* g = g_.data();
  for (int i = 0; i < n_; ++i)
    g[i] = -c[i];
  int j = 0;
  for (; j + 3 < r_; j += 4) {
    const double a = xf_[j], b = xf_[j + 1], e = xf_[j + 2], f = xf_[j + 3];
    const double *qa = qcol_[j], *qb = qcol_[j + 1], *qe = qcol_[j + 2], *qf = qcol_[j + 3];
    for (int i = 0; i < n_; ++i)
      g[i] += (a * qa[i] + b * qb[i]) + (e * qe[i] + f * qf[i]);
  }
  for (; j + 1 < r_; j += 2) {
    const double a = xf_[j], b = xf_[j + 1];
    const double *qa = qcol_[j], *qb = qcol_[j + 1];
    for (int i = 0; i < n_; ++i)
      g[i] += a * qa[i] + b * qb[i];
  }
  if (j < r_) {
    const double a = xf_[j];
    const double* qa = qcol_[j];
    for (int i = 0; i < n_; ++i)
      g[i] += a * qa[i];
  }
  if (dep_ >= 0) {
    const double a = x_dep_;
    const double* qa = q_ + dep_ * ld_;
    for (int i = 0; i < n_; ++i)
      g[i] += a * qa[i];
  }
  if (mode == Constraint::box)
    for (int k = 0; k < n_; ++k)
      if (ws.bounds[k] == Bound::upper) {
        const double* qk = q_ + k * ld_;
        for (int i = 0; i < n_; ++i)
          g[i] += qk[i];
      }
  for (int k = 0; k < r_; ++k)
    gf_[k] = g[fv_[k]];
  if (dep_ >= 0) g_dep_ = g[dep_];
  z_valid_ = false;
}

int ActiveSetQp::factorFromScratch() {
  if (dep_ >= 0) chooseDependent();
  const int r = r_;
  auto H = H_.topLeftCorner(r, r);
  // the reduced Hessian Z^T Q Z, Z = [I; -1^T] when sum(x) = 1 eliminates dep_: h_ab = Q_ab + Q_ll - Q_al - Q_lb
  const double* ql = dep_ >= 0 ? q_ + dep_ * ld_ : nullptr;
  const double q_ll = ql ? ql[dep_] : 0.0;
  double max_diag = 0.0;
  for (int b = 0; b < r; ++b) {
    const double* qb = qcol_[b];
    const double shift = ql ? q_ll - qb[dep_] : 0.0;
    for (int a = b; a < r; ++a)
      H(a, b) = qb[fv_[a]] + (ql ? shift - ql[fv_[a]] : 0.0);
    max_diag = std::max(max_diag, H(b, b));
  }
  const int rank = detail::pivotedCholesky(H, perm_, kPivotTolerance);
  z_valid_ = false;
  if (rank < r) {
    factor_valid_ = false; // H_ holds the pivoted factor for this step only
    return rank;
  }
  // put the free arrays in pivot order, so that factor row j is free entry j
  auto toPivotOrder = [&](auto* values, auto* scratch) {
    for (int j = 0; j < r; ++j)
      scratch[j] = values[perm_[j]];
    std::copy(scratch, scratch + r, values);
  };
  toPivotOrder(fv_.data(), order_int_.data());
  toPivotOrder(qcol_.data(), order_column_.data());
  toPivotOrder(xf_.data(), order_double_.data());
  toPivotOrder(gf_.data(), order_double_.data());
  for (int j = 0; j < r; ++j)
    inverse_pivot_[j] = 1.0 / H(j, j);
  factor_valid_ = true;
  factor_updates_ = 0;
  factor_max_diag_ = max_diag;
  return r;
}

void ActiveSetQp::appendFree(int variable, const double* column, double x, double g) {
  const int s = r_;
  if (factor_valid_ && factor_updates_ >= kMaxFactorUpdates) factor_valid_ = false; // rounding must not build up
  if (factor_valid_) {
    // the new row of the reduced Hessian, h(fv_, variable), and its diagonal entry
    double* L = H_.data();
    const Eigen::Index ld = H_.outerStride();
    double* w = work_.data();
    double diagonal = column[variable];
    if (dep_ >= 0) {
      const double* ql = q_ + dep_ * ld_;
      const double shift = ql[dep_] - column[dep_];
      for (int i = 0; i < s; ++i)
        w[i] = column[fv_[i]] - ql[fv_[i]] + shift;
      diagonal += ql[dep_] - 2.0 * column[dep_];
    } else {
      for (int i = 0; i < s; ++i)
        w[i] = column[fv_[i]];
    }
    // w = L^-1 h (column-oriented forward substitution), then the new pivot d = h_jj - w^T w
    for (int k = 0; k < s; ++k) {
      const double* lk = L + k * ld;
      const double wk = w[k] *= inverse_pivot_[k];
      for (int i = k + 1; i < s; ++i)
        w[i] -= lk[i] * wk;
    }
    double d = diagonal;
    for (int i = 0; i < s; ++i)
      d -= w[i] * w[i];
    const double max_diag = std::max(factor_max_diag_, diagonal);
    if (d > kPivotTolerance * max_diag) {
      for (int i = 0; i < s; ++i)
        L[s + i * ld] = w[i];
      const double pivot = std::sqrt(d);
      L[s + s * ld] = pivot;
      inverse_pivot_[s] = 1.0 / pivot;
      factor_max_diag_ = max_diag;
      ++factor_updates_;
      if (z_valid_) {
        // the new row of L z = b: w^T z + pivot z_s = b_s
        double b = (dep_ >= 0 ? g_dep_ : 0.0) - g;
        for (int i = 0; i < s; ++i)
          b -= w[i] * z_[i];
        z_[s] = b / pivot;
      }
    } else {
      factor_valid_ = false; // (nearly) dependent: the next step refactorizes with pivoting
    }
  }
  if (!factor_valid_) z_valid_ = false;
  fv_[s] = variable;
  qcol_[s] = column;
  xf_[s] = x;
  gf_[s] = g;
  r_ = s + 1;
}

void ActiveSetQp::removeFree(int row) {
  const int s = r_;
  if (factor_valid_ && factor_updates_ >= kMaxFactorUpdates) factor_valid_ = false;
  if (factor_valid_) {
    double* L = H_.data();
    const Eigen::Index ld = H_.outerStride();
    auto at = [&](int i, int j) -> double& { return L[i + j * ld]; };
    // Dropping row/column `row` of H = L L^T leaves the rows below it with L22 L22^T + v v^T, v = L(row+1:, row):
    // a rank-1 update (never a downdate, so always stable), done with plane rotations.
    // (the rotations mix column k with v; z's entry k mixes with v's the same way, v's starting as z_row)
    double* v = work_.data();
    for (int i = row + 1; i < s; ++i)
      v[i] = at(i, row);
    double* z = z_.data();
    double carried = z[row];
    // Each rotation's column is written one column left and one row up at once, which closes the gap there.
    for (int k = row + 1; k < s; ++k) {
      const double lkk = at(k, k), vk = v[k];
      const double radius = std::sqrt(lkk * lkk + vk * vk);
      const double inverse_radius = 1.0 / radius;
      const double c = lkk * inverse_radius, sn = vk * inverse_radius;
      inverse_pivot_[k - 1] = inverse_radius;
      const double zk = z[k];
      z[k - 1] = c * zk + sn * carried;
      carried = c * carried - sn * zk;
      const double* from = L + k * ld;
      double* to = L + (k - 1) * ld;
      to[k - 1] = radius;
      for (int i = k + 1; i < s; ++i) {
        const double lik = from[i], vi = v[i];
        to[i - 1] = c * lik + sn * vi;
        v[i] = c * vi - sn * lik;
      }
    }
    // the columns left of `row`: their rows below it move up one
    for (int j = 0; j < row; ++j) {
      double* lj = L + j * ld;
      for (int i = row + 1; i < s; ++i)
        lj[i - 1] = lj[i];
    }
    ++factor_updates_;
  } else {
    z_valid_ = false;
  }
  eraseFreeEntry(row);
}

void ActiveSetQp::eraseFreeEntry(int j) {
  for (int k = j + 1; k < r_; ++k) {
    fv_[k - 1] = fv_[k];
    qcol_[k - 1] = qcol_[k];
    xf_[k - 1] = xf_[k];
    gf_[k - 1] = gf_[k];
    yf_[k - 1] = yf_[k];
  }
  --r_;
}

ActiveSetQp::Step ActiveSetQp::computeStep(double gradient_scale, bool& zero_curvature) {
  zero_curvature = false;
  const int r = r_;
  if (r == 0) return Step::none; // nothing free, or only the dependent variable: no freedom left
  // stationary on the free variables already? With the sum held, the spread max g_F - min g_F bounds the projected
  // gradient max |g_i - mean g_F| (and is at most twice it), so testing it is safe and takes one pass.
  double g_max = -kInfinity, g_min = kInfinity;
#pragma omp simd reduction(max : g_max) reduction(min : g_min)
  for (int j = 0; j < r; ++j) {
    g_max = std::max(g_max, gf_[j]);
    g_min = std::min(g_min, gf_[j]);
  }
  double projected;
  if (dep_ >= 0) {
    projected = std::max(g_max, g_dep_) - std::min(g_min, g_dep_);
  } else {
    projected = std::max(g_max, -g_min);
  }
  if (projected <= kStationaryTolerance * gradient_scale) return Step::none;

  const double g_dependent = dep_ >= 0 ? g_dep_ : 0.0;
  const int rank = factor_valid_ ? r : factorFromScratch();
  double* y = yf_.data();
  if (rank == r) {
    // Full rank: the Newton step H y = b = -(g_a - g_l): z = L^-1 b (kept from the last step when it can be), then
    // the back substitution y = L^-T z (fv_ order).
    const double* L = H_.data();
    const Eigen::Index ld = H_.outerStride();
    const double* inverse = inverse_pivot_.data();
    double* z = z_.data();
    if (!z_valid_) {
      for (int j = 0; j < r; ++j)
        z[j] = g_dependent - gf_[j];
      for (int k = 0; k < r; ++k) {
        const double* lk = L + k * ld;
        const double zk = z[k] *= inverse[k];
        for (int i = k + 1; i < r; ++i)
          z[i] -= lk[i] * zk;
      }
      z_valid_ = true;
    }
    // (four rows at a time, then two, then one: their dot products over the entries solved so far are independent,
    // which shortens the chain of dependent additions that is the step's latency)
    int k = r - 1;
    for (; k >= 3; k -= 4) {
      const double *la = L + k * ld, *lb = L + (k - 1) * ld, *lc = L + (k - 2) * ld, *le = L + (k - 3) * ld;
      double dot_a = 0.0, dot_b = 0.0, dot_c = 0.0, dot_e = 0.0;
      for (int i = k + 1; i < r; ++i) {
        const double yi = y[i];
        dot_a += la[i] * yi;
        dot_b += lb[i] * yi;
        dot_c += lc[i] * yi;
        dot_e += le[i] * yi;
      }
      const double ya = (z[k] - dot_a) * inverse[k];
      const double yb = (z[k - 1] - dot_b - lb[k] * ya) * inverse[k - 1];
      const double yc = (z[k - 2] - dot_c - lc[k] * ya - lc[k - 1] * yb) * inverse[k - 2];
      const double ye = (z[k - 3] - dot_e - le[k] * ya - le[k - 1] * yb - le[k - 2] * yc) * inverse[k - 3];
      y[k] = ya;
      y[k - 1] = yb;
      y[k - 2] = yc;
      y[k - 3] = ye;
    }
    for (; k >= 1; k -= 2) {
      const double *la = L + k * ld, *lb = L + (k - 1) * ld;
      double dot_a = 0.0, dot_b = 0.0;
      for (int i = k + 1; i < r; ++i) {
        dot_a += la[i] * y[i];
        dot_b += lb[i] * y[i];
      }
      const double yk = (z[k] - dot_a) * inverse[k];
      y[k] = yk;
      y[k - 1] = (z[k - 1] - dot_b - lb[k] * yk) * inverse[k - 1];
    }
    if (k == 0) {
      double dot = 0.0;
      for (int i = 1; i < r; ++i)
        dot += L[i] * y[i];
      y[0] = (z[0] - dot) * inverse[0];
    }
  } else {
    // Rank deficient (in pivoted order): work with z = P b.
    auto H = H_.topLeftCorner(r, r);
    auto z = work_.head(r);
    for (int j = 0; j < r; ++j)
      z[j] = g_dependent - gf_[perm_[j]];
    auto L11 = H.topLeftCorner(rank, rank).triangularView<Eigen::Lower>();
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
    for (int j = 0; j < r; ++j)
      y[perm_[j]] = z[j];
  }
  if (dep_ >= 0) {
    double sum = 0.0;
    for (int j = 0; j < r; ++j)
      sum += y[j];
    y_dep_ = -sum;
  }
  return rank == r ? Step::newton : Step::other;
}

double ActiveSetQp::sumMultiplier() const {
  // stationarity on the free variables, g_i + mu = 0, in the least-squares sense
  if (dep_ < 0) return 0.0;
  double mu = -g_dep_;
  for (int j = 0; j < r_; ++j)
    mu -= gf_[j];
  return mu / static_cast<double>(r_ + 1);
}

double ActiveSetQp::kktResidual(const Eigen::Ref<const Eigen::VectorXd>& x, const WorkingSet& ws, Constraint mode,
                                double gradient_scale) const {
  // (the free arrays are the working set's free set here, and their gradient is the exact one)
  const double mu = sumMultiplier();
  // (selects rather than branches: the bounds' pattern is data)
  const bool box = mode == Constraint::box;
  double stationarity = 0.0, dual = 0.0, primal = 0.0, sum = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double xi = x[i], gi = g_[i];
    const Bound bound = ws.bounds[i];
    sum += xi;
    primal = std::max(primal, std::max(-xi, box ? xi - 1.0 : 0.0));
    const double shifted = gi + mu;
    stationarity = std::max(stationarity, bound == Bound::free ? std::abs(shifted) : 0.0);
    dual = std::max(dual, bound == Bound::lower ? -shifted : bound == Bound::upper ? gi : 0.0);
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
  const bool same_matrix = same_hessian && q_ == Q.data() && ld_ == Q.outerStride();
  q_ = Q.data();
  ld_ = Q.outerStride();
  // The gradient scale: the size of Q's entries (for PSD Q, |Q_ij| <= max diag; kept while Q is) and of c.
  if (!same_matrix) {
    q_max_diagonal_ = std::numeric_limits<double>::min();
    for (int i = 0; i < n_; ++i)
      q_max_diagonal_ = std::max(q_max_diagonal_, Q(i, i));
  }
  double gradient_scale = q_max_diagonal_;
  const double* c_data = c.data();
#pragma omp simd reduction(max : gradient_scale)
  for (int i = 0; i < n_; ++i)
    gradient_scale = std::max(gradient_scale, std::abs(c_data[i]));
  // The factor left by the last solve belongs to its final free set; the warm start usually begins there (the working
  // set it returned, unchanged), so with the same Q it is kept (and then updated) instead of recomputed.
  const bool same_working_set = same_matrix && last_valid_ && ws.sum_active == sum_last_ &&
                                std::equal(ws.bounds.begin(), ws.bounds.end(), bounds_last_.begin());
  if (!same_working_set)
    for (int i = 0; i < n_; ++i)
      setBound(ws, i, ws.bounds[i]);
  if (same_working_set || (same_matrix && freeSetMatches(ws))) {
    for (int j = 0; j < r_; ++j)
      xf_[j] = x[fv_[j]];
    if (dep_ >= 0) x_dep_ = x[dep_];
  } else {
    loadFreeSet(x, ws);
  }
  // g_ is exact on every variable at the start and after each refresh. A step updates only the free entries (the
  // next step needs only those, at O(r^2) instead of O(n r)); the bounds' entries, which the multipliers need, are
  // refreshed exactly at each stationary point, which also keeps rounding in the step-by-step updates from building up.
  // (warm-started at the last solve's answer with the same Q, the gradient there is the last one shifted by the change
  // in c: O(n) instead of a product with Q)
  if (same_matrix && last_valid_ && x == x_last_) {
    g_ += c_last_ - c;
    for (int j = 0; j < r_; ++j)
      gf_[j] = g_[fv_[j]];
    if (dep_ >= 0) g_dep_ = g_[dep_];
  } else {
    refreshGradient(c, x, mode, ws);
  }
  bool g_exact = true;
  z_valid_ = false; // (c has changed)
  const double upper = mode == Constraint::box ? 1.0 : kInfinity;

  while (result.iterations < max_iterations) {
    bool zero_curvature = false;
    Step step = computeStep(gradient_scale, zero_curvature);
    if (step == Step::none && !g_exact) {
      // Stationary by the step-by-step gradient: refresh it exactly (the multipliers need the bounds' entries) and
      // check again; a step here corrects drift.
      refreshGradient(c, x, mode, ws);
      g_exact = true;
      step = computeStep(gradient_scale, zero_curvature);
    }
    if (step == Step::none) {
      // stationary: the reduced gradient counts as 0, and so does z
      std::fill(z_.data(), z_.data() + r_, 0.0);
      z_valid_ = factor_valid_;
      // The constraint with the most negative multiplier (lowest index on ties; the sum wins ties, which arise when a
      // variable's column of Q and its c are zero and its multiplier is exactly the sum's), or none.
      const double mu = sumMultiplier();
      // Each bound's multiplier is an affine function of g_i and mu (see setBound), so the scan is a vectorized min
      // over every variable (the free ones give +inf); then the first index with that value. (Which multipliers are
      // negative is data, which a branch per variable would mispredict.)
      int release = -1;
      const double threshold = -kMultiplierTolerance * gradient_scale;
      double most_negative = threshold;
      const double *g = g_.data(), *sign = lambda_sign_.data(), *mu_part = lambda_mu_.data(),
                   *offset = lambda_offset_.data();
      double* lambda = work_.data();
#pragma omp simd reduction(min : most_negative)
      for (int i = 0; i < n_; ++i) {
        lambda[i] = sign[i] * g[i] + mu_part[i] * mu + offset[i];
        most_negative = std::min(most_negative, lambda[i]);
      }
      if (most_negative < threshold) release = static_cast<int>(std::find(lambda, lambda + n_, most_negative) - lambda);
      if (dep_ >= 0 && mu <= most_negative) {
        // release sum(x) = 1: the dependent variable becomes an ordinary free one
        ws.sum_active = false;
        const int l = dep_;
        dep_ = -1;
        factor_valid_ = false;
        appendFree(l, q_ + l * ld_, x_dep_, g_dep_);
      } else if (release >= 0) {
        setBound(ws, release, Bound::free);
        appendFree(release, q_ + release * ld_, x[release], g[release]);
      } else {
        result.converged = true;
        break;
      }
      ++result.iterations;
      continue;
    }

    // Step length: the largest alpha in (0, 1] (or the curvature minimum on a zero-curvature direction) that
    // keeps x feasible; the first constraint it hits joins the working set.
    const int r = r_;
    double* xf = xf_.data();
    double* gf = gf_.data();
    const double* y = yf_.data();
    double alpha = 1.0;
    if (zero_curvature) {
      double slope = 0.0, curvature = 0.0;
      for (int j = 0; j < r; ++j)
        slope += gf[j] * y[j];
      if (dep_ >= 0) slope += g_dep_ * y_dep_;
      for (int a = 0; a < r + (dep_ >= 0); ++a) {
        const double* qa = a < r ? qcol_[a] : q_ + dep_ * ld_;
        const double ya = a < r ? y[a] : y_dep_;
        double qp = 0.0;
        for (int b = 0; b < r; ++b)
          qp += qa[fv_[b]] * y[b];
        if (dep_ >= 0) qp += qa[dep_] * y_dep_;
        curvature += ya * qp;
      }
      alpha = (curvature > 0.0 && slope < 0.0) ? -slope / curvature : kInfinity;
    }
    int blocking = -1; // the free entry that hits its bound first (r for the dependent variable)
    bool blocking_sum = false;
    double x_sum = 0.0, p_sum = 0.0;
    {
      // The first entry with the smallest distance to the bound p_j points at, over |p_j|, blocks (selects: the
      // signs of p are data). Counted first without dividing: an entry can block only if the full step x + alpha p
      // leaves [0, upper], and most Newton steps are not blocked at all.
      const bool box = mode == Constraint::box;
      int candidates = 0;
#pragma omp simd reduction(+ : candidates, x_sum, p_sum)
      for (int j = 0; j < r; ++j) {
        const double reached = xf[j] + alpha * y[j];
        candidates += (reached < 0.0) | (box & (reached > 1.0));
        x_sum += xf[j];
        p_sum += y[j];
      }
      double nearest = alpha;
      double* ratio = work_.data();
      if (candidates > 0) {
#pragma omp simd reduction(min : nearest)
        for (int j = 0; j < r; ++j) {
          const double pj = y[j];
          const double room = pj < 0.0 ? xf[j] : upper - xf[j];
          const double quotient = room / std::abs(pj); // (always divided, so that the selects need no branch)
          ratio[j] = pj == 0.0 ? kInfinity : quotient;
          nearest = std::min(nearest, ratio[j]);
        }
      }
      if (nearest < alpha) {
        alpha = nearest;
        blocking = static_cast<int>(std::find(ratio, ratio + r, nearest) - ratio);
      }
    }
    if (dep_ >= 0 && y_dep_ < 0.0) {
      // (the dependent variable exists in simplex mode only, where the upper bound is the sum's)
      const double a = x_dep_ / -y_dep_;
      if (a < alpha) {
        alpha = a;
        blocking = r;
      }
    }
    if (mode == Constraint::simplex && dep_ < 0 && p_sum > 0.0) {
      // (the simplex has no upper bounds and its lower bounds sit at 0, so sum(x) is the free variables' sum)
      const double a = std::max(0.0, 1.0 - x_sum) / p_sum;
      if (a < alpha) {
        alpha = a;
        blocking = -1;
        blocking_sum = true;
      }
    }
    if (!std::isfinite(alpha)) alpha = 0.0; // no curvature and no constraint ahead: only possible for p ~ 0
    alpha = std::max(alpha, 0.0);
    // x += alpha p, and the free gradient along: a Newton step removes the fraction alpha of the reduced gradient
    // Z^T g_F (Z^T Q_FF Z y = -Z^T g_F), so g_F needs no product with Q. g_F is then exact only up to a multiple of
    // 1 when the sum is held, which nothing reads before the next refresh (steps see Z^T g_F, the multipliers are
    // taken after a refresh). Other steps update g_F += alpha Q_FF p_F.
    if (alpha != 0.0) {
      g_exact = false;
      if (step == Step::newton) {
        const double g_dependent = dep_ >= 0 ? g_dep_ : 0.0, keep = 1.0 - alpha;
        for (int j = 0; j < r; ++j) {
          xf[j] += alpha * y[j];
          gf[j] = g_dependent + keep * (gf[j] - g_dependent);
        }
        if (z_valid_)
          for (int j = 0; j < r; ++j)
            z_[j] *= keep;
      } else {
        z_valid_ = false;
        const int count = r + (dep_ >= 0);
        for (int b = 0; b < count; ++b) {
          const double* qb = b < r ? qcol_[b] : q_ + dep_ * ld_;
          const double db = alpha * (b < r ? y[b] : y_dep_);
          for (int a = 0; a < r; ++a)
            gf[a] += db * qb[fv_[a]];
          if (dep_ >= 0) g_dep_ += db * qb[dep_];
        }
        for (int j = 0; j < r; ++j)
          xf[j] += alpha * y[j];
      }
      if (dep_ >= 0) x_dep_ += alpha * y_dep_;
    }
    // A variable the step drove to within kBoundSnap of a bound (but not past the blocking one) joins the working
    // set there too: a Newton step whose minimizer lies on a bound lands on it only up to rounding, and a weight
    // left free at 1e-17 would stay in every later factorization (and frame, through the warm start).
    // (the blocking variable goes onto its bound the same way, exactly)
    // (bitwise, so that the count below compiles without a branch per entry)
    auto snapsLow = [](double xj, double pj) { return (pj < 0.0) & (xj < kBoundSnap); };
    auto snapsHigh = [&](double xj, double pj) {
      return (mode == Constraint::box) & (pj > 0.0) & (xj > 1.0 - kBoundSnap);
    };
    auto snapOf = [&](int j, double xj, double pj) {
      if (j == blocking) return pj < 0.0 ? Bound::lower : Bound::upper;
      if (snapsLow(xj, pj)) return Bound::lower;
      if (snapsHigh(xj, pj)) return Bound::upper;
      return Bound::free;
    };
    // (the blocking variable's move only undoes the rounding of x + alpha p: its effect on the gradient, of order
    // eps * |Q|, is far below the stationarity tolerance, and the next refresh is exact anyway)
    auto moveToBound = [&](int variable, double& xj, Bound bound, bool rounding_only) {
      const double target = bound == Bound::lower ? 0.0 : 1.0;
      const double delta = target - xj;
      if (delta != 0.0 && !rounding_only) {
        const double* qv = q_ + variable * ld_;
        for (int a = 0; a < r_; ++a)
          gf_[a] += delta * qv[fv_[a]];
        if (dep_ >= 0) g_dep_ += delta * qv[dep_];
        g_exact = false;
      }
      xj = target;
      x[variable] = target;
      setBound(ws, variable, bound);
    };
    // Usually only the blocking entry leaves; the others are checked without branching on each.
    int others = 0;
    for (int j = 0; j < r_; ++j)
      others += (snapsLow(xf[j], y[j]) | snapsHigh(xf[j], y[j])) & (j != blocking);
    if (others == 0) {
      if (blocking >= 0 && blocking < r) {
        moveToBound(fv_[blocking], xf[blocking], y[blocking] < 0.0 ? Bound::lower : Bound::upper, true);
        removeFree(blocking);
      }
    } else {
      // the free entries that leave, from the last down (a removal shifts the entries after it)
      for (int j = r - 1; j >= 0; --j) {
        const Bound bound = snapOf(j, xf[j], y[j]);
        if (bound == Bound::free) continue;
        // (z is kept through the blocking variable's move, which only undoes rounding; a snap is a real change)
        if (j != blocking) z_valid_ = false;
        moveToBound(fv_[j], xf[j], bound, j == blocking);
        removeFree(j);
      }
    }
    if (dep_ >= 0) {
      const Bound bound = snapOf(r, x_dep_, y_dep_);
      if (bound != Bound::free) {
        moveToBound(dep_, x_dep_, bound, r == blocking);
        // sum(x) = 1 still holds on the others: another free variable becomes the dependent one
        dep_ = -1;
        if (r_ > 0) {
          chooseDependent();
        } else {
          ws.sum_active = false; // (only by rounding: nothing free is left to carry the sum)
        }
      }
    }
    if (blocking_sum && r_ > 0) {
      ws.sum_active = true;
      chooseDependent();
    }
    ++result.iterations;
  }
  if (!g_exact) refreshGradient(c, x, mode, ws); // (iteration limit) the reported residual and gradient are exact
  storeFree(x);
  result.kkt_residual = kktResidual(x, ws, mode, gradient_scale);
  x_last_ = x;
  c_last_ = c;
  std::copy(ws.bounds.begin(), ws.bounds.end(), bounds_last_.begin());
  sum_last_ = ws.sum_active;
  last_valid_ = true;
  return result;
}

} // namespace solver
