// The active-set QP core: KKT on many random problems, brute-force agreement, degenerate cases.
#include <gtest/gtest.h>

#include "qp_reference.h"
#include "solver/active_set_qp.h"

namespace {

using solver::ActiveSetQp;
using solver::Constraint;
using solver::WorkingSet;

struct Solved {
  Eigen::VectorXd x;
  solver::QpResult result;
  WorkingSet ws;
};

Solved solveCold(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c, Constraint mode, int max_iterations = 10000) {
  const int n = static_cast<int>(Q.rows());
  ActiveSetQp qp(n);
  Solved s{Eigen::VectorXd::Zero(n), {}, WorkingSet::coldStart(n)};
  s.result = qp.solve(Q, c, mode, s.x, s.ws, max_iterations);
  return s;
}

void expectFeasible(const Eigen::VectorXd& x, Constraint mode) {
  EXPECT_GE(x.minCoeff(), 0.0);
  if (mode == Constraint::box) {
    EXPECT_LE(x.maxCoeff(), 1.0);
  } else {
    EXPECT_LE(x.sum(), 1.0 + 1e-12);
  }
}

// >= 10,000 random problems over the sizes the issue names, both constraint sets, full rank and rank deficient.
TEST(ActiveSetQp, KktHoldsOnTenThousandRandomProblems) {
  struct Size {
    int n, count;
  };
  const Size sizes[] = {{1, 2500}, {2, 2500}, {5, 2500}, {20, 1500}, {53, 800}, {150, 300}};
  std::mt19937_64 rng(20261214);
  int solved = 0;
  double worst = 0.0;
  for (const Size& size : sizes) {
    for (int trial = 0; trial < size.count; ++trial) {
      // every fourth problem has fewer rows than unknowns: a singular Hessian
      const int rows = (trial % 4 == 3) ? std::max(1, size.n / 2) : 3 * size.n + 3;
      const test::LsqProblem p = test::randomProblem(rng, size.n, rows);
      const Constraint mode = trial % 2 ? Constraint::box : Constraint::simplex;
      const Solved s = solveCold(p.Q, p.c, mode);
      ASSERT_TRUE(s.result.converged) << "n=" << size.n << " trial " << trial;
      ASSERT_TRUE(s.x.allFinite());
      expectFeasible(s.x, mode);
      const double kkt = test::kktResidual(p.Q, p.c, s.x, mode);
      worst = std::max(worst, kkt);
      ASSERT_LE(kkt, 1e-10) << "n=" << size.n << " trial " << trial << " mode " << solver::constraintName(mode);
      EXPECT_LE(s.result.kkt_residual, 1e-10);
      ++solved;
    }
  }
  EXPECT_GE(solved, 10000);
  RecordProperty("worst_kkt", std::to_string(worst));
}

TEST(ActiveSetQp, MatchesBruteForceEnumerationUpToEightShapes) {
  std::mt19937_64 rng(7);
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < 60; ++trial) {
      const test::LsqProblem p = test::randomProblem(rng, n, 3 * n + 2); // full rank: the minimizer is unique
      for (Constraint mode : {Constraint::simplex, Constraint::box}) {
        const Solved s = solveCold(p.Q, p.c, mode);
        const Eigen::VectorXd expected = test::bruteForce(p.Q, p.c, mode);
        ASSERT_TRUE(s.result.converged);
        EXPECT_LE((s.x - expected).cwiseAbs().maxCoeff(), 1e-9)
            << "n=" << n << " trial " << trial << " mode " << solver::constraintName(mode) << "\nours  "
            << s.x.transpose() << "\nbrute " << expected.transpose();
      }
    }
  }
}

TEST(ActiveSetQp, WarmStartGivesTheColdAnswer) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 20;
    const test::LsqProblem a = test::randomProblem(rng, n, 70), b = test::randomProblem(rng, n, 70);
    for (Constraint mode : {Constraint::simplex, Constraint::box}) {
      // warm: solve problem a, then start problem b from a's solution and working set
      ActiveSetQp qp(n);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      WorkingSet ws = WorkingSet::coldStart(n);
      qp.solve(a.Q, a.c, mode, x, ws, 10000);
      const auto warm = qp.solve(b.Q, b.c, mode, x, ws, 10000);
      const Solved cold = solveCold(b.Q, b.c, mode);
      ASSERT_TRUE(warm.converged);
      EXPECT_LE((x - cold.x).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(ActiveSetQp, WarmStartAtTheOptimumTakesNoStep) {
  std::mt19937_64 rng(3);
  const test::LsqProblem p = test::randomProblem(rng, 53, 255);
  ActiveSetQp qp(53);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(53);
  WorkingSet ws = WorkingSet::coldStart(53);
  const auto first = qp.solve(p.Q, p.c, Constraint::simplex, x, ws, 10000);
  const Eigen::VectorXd solution = x;
  const auto again = qp.solve(p.Q, p.c, Constraint::simplex, x, ws, 10000);
  EXPECT_GT(first.iterations, 0);
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(x, solution);
}

// Duplicate columns:  D = [d d e]  -> Q is singular; any split of the duplicate is optimal, the answer must be
// finite, feasible, KKT, and the same on every run.
TEST(ActiveSetQp, DuplicateColumnsGiveADeterministicMinimizer) {
  std::mt19937_64 rng(11);
  test::LsqProblem p = test::randomProblem(rng, 6, 30);
  p.D.col(3) = p.D.col(1);
  p.D.col(5) = p.D.col(1);
  p.Q = p.D.transpose() * p.D;
  p.c = p.D.transpose() * p.r;
  for (Constraint mode : {Constraint::simplex, Constraint::box}) {
    const Solved a = solveCold(p.Q, p.c, mode), b = solveCold(p.Q, p.c, mode);
    ASSERT_TRUE(a.result.converged);
    ASSERT_TRUE(a.x.allFinite());
    EXPECT_EQ(a.x, b.x);
    EXPECT_LE(test::kktResidual(p.Q, p.c, a.x, mode), 1e-10);
  }
}

TEST(ActiveSetQp, ZeroHessianAndZeroGradientKeepTheStart) {
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(4, 4);
  const Eigen::VectorXd c = Eigen::VectorXd::Zero(4);
  const Solved s = solveCold(Q, c, Constraint::simplex);
  EXPECT_TRUE(s.result.converged);
  EXPECT_EQ(s.x, Eigen::VectorXd::Zero(4));
}

TEST(ActiveSetQp, LinearObjectiveGoesToTheBestVertex) {
  // Q = 0, c = (1, 3, 2): maximise c^T x on the simplex -> x = e_1 (weight 1 on the second shape)
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(3, 3);
  const Eigen::Vector3d c(1, 3, 2);
  const Solved simplex = solveCold(Q, c, Constraint::simplex);
  EXPECT_TRUE(simplex.result.converged);
  EXPECT_EQ(simplex.x, Eigen::Vector3d(0, 1, 0));
  // box: every positive c_i goes to its upper bound
  const Solved box = solveCold(Q, c, Constraint::box);
  EXPECT_EQ(box.x, Eigen::Vector3d(1, 1, 1));
}

TEST(ActiveSetQp, IterationLimitIsReportedAndLeavesAFeasiblePoint) {
  std::mt19937_64 rng(5);
  const test::LsqProblem p = test::randomProblem(rng, 53, 200);
  const Solved s = solveCold(p.Q, p.c, Constraint::simplex, 2);
  EXPECT_FALSE(s.result.converged);
  EXPECT_EQ(s.result.iterations, 2);
  expectFeasible(s.x, Constraint::simplex);
}

} // namespace

namespace {

// A chain of solves on one Q with changing c, each warm-started from the last answer and told that Q is unchanged
// (so the cached factorization and the last gradient are reused), must give the cold answer every time: full rank
// and singular (duplicated columns), both constraint sets.
TEST(ActiveSetQp, ReusingTheFactorAcrossSolvesGivesTheColdAnswer) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 30;
    test::LsqProblem p = test::randomProblem(rng, n, 60);
    if (trial % 2) {
      p.D.col(7) = p.D.col(3);
      p.D.col(12) = 0.5 * (p.D.col(3) + p.D.col(5));
      p.Q = p.D.transpose() * p.D;
    }
    for (Constraint mode : {Constraint::simplex, Constraint::box}) {
      ActiveSetQp qp(n);
      Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
      WorkingSet ws = WorkingSet::coldStart(n);
      Eigen::VectorXd r = p.r;
      for (int frame = 0; frame < 25; ++frame) {
        for (int i = 0; i < r.size(); ++i)
          r[i] += 0.05 * normal(rng); // a smoothly drifting target
        const Eigen::VectorXd c = p.D.transpose() * r;
        // the same warm start without the reuse: the same path (iterations) to the same point
        Eigen::VectorXd x_fresh = x;
        WorkingSet ws_fresh = ws;
        const auto fresh = ActiveSetQp(n).solve(p.Q, c, mode, x_fresh, ws_fresh, 10000);
        const auto warm = qp.solve(p.Q, c, mode, x, ws, 10000, frame > 0);
        ASSERT_TRUE(warm.converged) << "trial " << trial << " frame " << frame;
        EXPECT_EQ(warm.iterations, fresh.iterations) << "trial " << trial << " frame " << frame;
        EXPECT_LE((x - x_fresh).cwiseAbs().maxCoeff(), 1e-12) << "trial " << trial << " frame " << frame;
        EXPECT_LE(test::kktResidual(p.Q, c, x, mode), 1e-10) << "trial " << trial << " frame " << frame;
        // the gradient the solver reports is Q x - c at the answer (the objective is computed from it)
        EXPECT_LE((qp.gradient() - (p.Q * x - c)).cwiseAbs().maxCoeff(), 1e-10 * test::gradientScale(p.Q, c));
        const Solved cold = solveCold(p.Q, c, mode);
        const double f_warm = x.dot(p.Q * x) - 2.0 * c.dot(x), f_cold = cold.x.dot(p.Q * cold.x) - 2.0 * c.dot(cold.x);
        EXPECT_LE(std::abs(f_warm - f_cold), 1e-10 * (std::abs(f_cold) + r.squaredNorm()));
        if (trial % 2 == 0) {
          EXPECT_LE((x - cold.x).cwiseAbs().maxCoeff(), 1e-8); // unique minimizer
        }
      }
    }
  }
}

// Stopped by the iteration limit in the middle of a solve, the reported gradient and KKT residual are still those of
// the returned point.
TEST(ActiveSetQp, IterationLimitReportsTheGradientOfTheReturnedPoint) {
  std::mt19937_64 rng(22);
  const test::LsqProblem p = test::randomProblem(rng, 40, 150);
  for (int limit : {3, 6, 9}) {
    ActiveSetQp qp(40);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(40);
    WorkingSet ws = WorkingSet::coldStart(40);
    const auto result = qp.solve(p.Q, p.c, Constraint::simplex, x, ws, limit);
    EXPECT_FALSE(result.converged);
    EXPECT_LE((qp.gradient() - (p.Q * x - p.c)).cwiseAbs().maxCoeff(), 1e-12 * test::gradientScale(p.Q, p.c));
    EXPECT_GT(result.kkt_residual, 1e-10); // not optimal yet, and the residual says so
  }
}

} // namespace
