#pragma once
// Independent references for the solver tests: random problems, a KKT checker and brute-force active sets.
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "solver/settings.h"

namespace test {

// A least-squares QP: min ||D x - r||^2 = x^T Q x - 2 c^T x + r^T r, with Q = D^T D and c = D^T r.
struct LsqProblem {
  Eigen::MatrixXd D; // rows by n
  Eigen::VectorXd r; // rows
  Eigen::MatrixXd Q; // n by n
  Eigen::VectorXd c; // n
  double constant = 0.0;
  double objective(const Eigen::VectorXd& x) const { return x.dot(Q * x) - 2.0 * c.dot(x) + constant; }
};

// Poses around a neutral, like a blendshape basis: targets inside and outside the hull, with noise.
inline LsqProblem randomProblem(std::mt19937_64& rng, int n, int rows) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  LsqProblem p;
  p.D.resize(rows, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < rows; ++i)
      p.D(i, j) = normal(rng);
  Eigen::VectorXd x_true = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j)
    if (uniform(rng) < 0.3) x_true[j] = uniform(rng) * 1.5 / std::max(1, n / 4);
  p.r = p.D * x_true;
  for (int i = 0; i < rows; ++i)
    p.r[i] += 0.1 * normal(rng);
  p.Q = p.D.transpose() * p.D;
  p.c = p.D.transpose() * p.r;
  p.constant = p.r.squaredNorm();
  return p;
}

inline double gradientScale(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c) {
  return std::max({Q.cwiseAbs().maxCoeff(), c.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min()});
}

// The natural KKT residual, relative: 0 exactly at a KKT point. Independent of the solver's own bookkeeping.
inline double kktResidual(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c, const Eigen::VectorXd& x,
                          solver::Constraint mode) {
  const double scale = gradientScale(Q, c);
  const Eigen::VectorXd g = (Q * x - c) / scale; // half the gradient, scaled
  double residual = 0.0;
  if (mode == solver::Constraint::box) {
    for (int i = 0; i < x.size(); ++i)
      residual = std::max(residual, std::abs(x[i] - std::clamp(x[i] - g[i], 0.0, 1.0)));
    return residual;
  }
  // simplex: g_i + mu >= 0, = 0 where x_i > 0, mu >= 0 and mu (1 - sum x) = 0
  const double sum = x.sum();
  double mu = 0.0;
  if (sum > 1.0 - 1e-9) {
    int largest = 0;
    x.maxCoeff(&largest);
    mu = -g[largest];
    residual = std::max(residual, std::max(0.0, -mu));
  }
  residual = std::max(residual, std::max(0.0, sum - 1.0));
  for (int i = 0; i < x.size(); ++i)
    residual = std::max(residual, std::abs(std::min(x[i], g[i] + mu)));
  return residual;
}

// Brute force: try every assignment of variables to {free, 0, 1 (box only)} and, for the simplex, the sum constraint
// on or off; keep the feasible stationary candidate of least objective. Needs Q positive definite. n <= 8.
inline Eigen::VectorXd bruteForce(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c, solver::Constraint mode) {
  const int n = static_cast<int>(Q.rows());
  const int states = mode == solver::Constraint::box ? 3 : 2;
  int combos = 1;
  for (int i = 0; i < n; ++i)
    combos *= states;
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  double best_f = 0.0; // x = 0 is feasible in both modes, f = 0
  for (int code = 0; code < combos; ++code) {
    for (int sum_on = 0; sum_on < (mode == solver::Constraint::simplex ? 2 : 1); ++sum_on) {
      std::vector<int> state(n), free;
      int rest = code;
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < n; ++i) {
        state[i] = rest % states;
        rest /= states;
        if (state[i] == 0) free.push_back(i);
        if (state[i] == 2) x[i] = 1.0;
      }
      const int m = static_cast<int>(free.size());
      if (m == 0 && !sum_on) {
        // all fixed: nothing to solve
      } else if (m == 0) {
        continue;
      } else {
        // KKT system on the free variables: Q_FF x_F (+ mu 1) = c_F - Q_F,fixed x_fixed, (1^T x_F = 1)
        const int size = m + sum_on;
        Eigen::MatrixXd K = Eigen::MatrixXd::Zero(size, size);
        Eigen::VectorXd rhs(size);
        for (int a = 0; a < m; ++a) {
          for (int b = 0; b < m; ++b)
            K(a, b) = Q(free[a], free[b]);
          rhs[a] = c[free[a]] - Q.row(free[a]).dot(x);
          if (sum_on) K(a, m) = K(m, a) = 1.0;
        }
        if (sum_on) rhs[m] = 1.0;
        const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
        for (int a = 0; a < m; ++a)
          x[free[a]] = sol[a];
      }
      bool feasible = (x.array() >= -1e-12).all();
      if (mode == solver::Constraint::box) feasible = feasible && (x.array() <= 1.0 + 1e-12).all();
      if (mode == solver::Constraint::simplex) feasible = feasible && x.sum() <= 1.0 + 1e-12;
      if (!feasible) continue;
      const double f = x.dot(Q * x) - 2.0 * c.dot(x);
      if (f < best_f) {
        best_f = f;
        best = x;
      }
    }
  }
  return best;
}

} // namespace test
