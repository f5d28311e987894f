// Agreement with an independent solver: ALGLIB's dense QP (minqp, BLEIC) on random problems and on BlendSolver frames.
//
// The measure is the full least-squares objective f(x) = ||D x - r||^2 (constant term included), evaluated on the
// residuals: |f_ours - f_alglib| <= 1e-9 f_alglib. Our solver is exact (KKT to ~1e-13), so ALGLIB's stopping
// criteria are set tight enough for this to be a statement about our solver, not about ALGLIB's.
#ifdef MOCAPBLEND_HAVE_ALGLIB

#include <gtest/gtest.h>
#include <optimization.h>

#include <cmath>
#include <random>
#include <sstream>

#include "qp_reference.h"
#include "solver/active_set_qp.h"
#include "solver/blend_solver.h"

namespace {

using solver::Constraint;

constexpr double kRelativeTolerance = 1e-9;

struct AlglibResult {
  Eigen::VectorXd x;
  int termination = 0; // ALGLIB's terminationtype, > 0 on success
};

// ALGLIB minqp on  min x^T Q x - 2 c^T x  s.t. x >= 0 and sum(x) <= 1 (simplex) or x <= 1 (box), as ALGLIB's
// min 0.5 x^T (2Q) x + (-2c)^T x, bounds by minqpsetbc, the sum by minqpsetlc. BLEIC from x = 0 (feasible), with
// only a step-length stopping criterion of 1e-13: its default stops at about 1e-6 relative in the objective.
AlglibResult alglibSolve(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c, Constraint mode) {
  const int n = static_cast<int>(Q.rows());
  alglib::real_2d_array a;
  alglib::real_1d_array b, lower, upper, scale, start;
  a.setlength(n, n);
  b.setlength(n);
  lower.setlength(n);
  upper.setlength(n);
  scale.setlength(n);
  start.setlength(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      a[i][j] = 2.0 * Q(i, j);
    b[i] = -2.0 * c[i];
    lower[i] = 0.0;
    upper[i] = 1.0;
    scale[i] = 1.0;
    start[i] = 0.0;
  }
  alglib::minqpstate state;
  alglib::minqpcreate(n, state);
  alglib::minqpsetquadraticterm(state, a, true);
  alglib::minqpsetlinearterm(state, b);
  alglib::minqpsetbc(state, lower, upper);
  alglib::minqpsetscale(state, scale);
  alglib::minqpsetstartingpoint(state, start);
  if (mode == Constraint::simplex) {
    alglib::real_2d_array row;
    row.setlength(1, n + 1);
    for (int i = 0; i <= n; ++i)
      row[0][i] = 1.0;
    alglib::integer_1d_array type;
    type.setlength(1);
    type[0] = -1; // row . x <= 1
    alglib::minqpsetlc(state, row, type);
  }
  alglib::minqpsetalgobleic(state, 0.0, 0.0, 1e-13, 0);
  alglib::minqpoptimize(state);
  alglib::real_1d_array x;
  alglib::minqpreport report;
  alglib::minqpresults(state, x, report);
  AlglibResult result;
  result.x.resize(n);
  for (int i = 0; i < n; ++i)
    result.x[i] = x[i];
  result.termination = static_cast<int>(report.terminationtype);
  return result;
}

double leastSquares(const test::LsqProblem& p, const Eigen::VectorXd& x) {
  return (p.D * x - p.r).squaredNorm();
}

// The feasibility ALGLIB's answer must have for its objective to be comparable.
double infeasibility(const Eigen::VectorXd& x, Constraint mode) {
  double worst = std::max(0.0, -x.minCoeff());
  if (mode == Constraint::box) worst = std::max(worst, x.maxCoeff() - 1.0);
  if (mode == Constraint::simplex) worst = std::max(worst, x.sum() - 1.0);
  return worst;
}

// 320 random problems: 4 sizes x 2 constraint sets x 40, every fourth with a duplicated column (singular Q). All are
// overdetermined with noise, so the optimum f* is well away from 0 and the relative measure is meaningful.
TEST(AlglibAgreement, RandomProblemsReachTheSameObjective) {
  std::mt19937_64 rng(20240611);
  double worst = 0.0;
  int compared = 0;
  for (int n : {2, 5, 20, 53}) {
    for (Constraint mode : {Constraint::simplex, Constraint::box}) {
      for (int trial = 0; trial < 40; ++trial) {
        test::LsqProblem p = test::randomProblem(rng, n, 3 * n + 3);
        if (trial % 4 == 3 && n >= 2) {
          p.D.col(n - 1) = p.D.col(0);
          p.Q = p.D.transpose() * p.D;
          p.c = p.D.transpose() * p.r;
        }
        solver::ActiveSetQp qp(n);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        solver::WorkingSet ws = solver::WorkingSet::coldStart(n);
        ASSERT_TRUE(qp.solve(p.Q, p.c, mode, x, ws, 100000).converged);
        const AlglibResult reference = alglibSolve(p.Q, p.c, mode);
        ASSERT_GT(reference.termination, 0) << "ALGLIB failed, n=" << n << " trial " << trial;
        ASSERT_LE(infeasibility(reference.x, mode), 1e-12);
        const double ours = leastSquares(p, x), theirs = leastSquares(p, reference.x);
        ASSERT_GT(theirs, 0.0);
        const double gap = (ours - theirs) / theirs;
        worst = std::max(worst, std::abs(gap));
        EXPECT_LE(std::abs(gap), kRelativeTolerance)
            << "n=" << n << " trial " << trial << " mode " << solver::constraintName(mode) << " ours " << ours
            << " ALGLIB " << theirs;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 320);
  std::ostringstream text;
  text << std::scientific << worst;
  RecordProperty("worst_relative_gap", text.str());
}

// BlendSolver over a short take with occlusions that start, persist and end (the downdated Hessian is cached while
// the set of missing markers stays the same), warm-started frame to frame: every region-frame agrees with ALGLIB on
// the region's dense problem.
TEST(AlglibAgreement, BlendSolverFramesWithOcclusionsReachTheSameObjective) {
  std::mt19937_64 rng(77);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int markers = 30, shapes = 12, regions = 3, frames = 40;
  Eigen::MatrixXd S(3 * markers, shapes + 1), A(markers, regions);
  for (int i = 0; i < S.rows(); ++i)
    S(i, 0) = 100.0 * normal(rng);
  for (int j = 1; j <= shapes; ++j)
    for (int i = 0; i < S.rows(); ++i)
      S(i, j) = S(i, 0) + 5.0 * normal(rng);
  for (int k = 0; k < regions; ++k)
    for (int q = 0; q < markers; ++q)
      A(q, k) = uniform(rng) < 0.3 ? 0.0 : uniform(rng);
  // the pure problem in both constraint sets, and the simplex with both penalties (the smoothing anchor is the
  // previous frame's answer, zero before the first frame)
  solver::Settings variants[3];
  variants[1].constraint = Constraint::box;
  variants[2].damping = 0.5;
  variants[2].smoothing = 2.0;
  for (const solver::Settings& settings : variants) {
    const Constraint mode = settings.constraint;
    solver::BlendSolver blend;
    ASSERT_EQ(blend.setup(S, A, settings), "");
    Eigen::MatrixXd W(shapes, regions), W_previous = Eigen::MatrixXd::Zero(shapes, regions);
    for (int f = 0; f < frames; ++f) {
      // markers 3 and 7 drop out for frames 5-14, marker 3 alone for 15-19, markers 11-13 for 25-32
      std::vector<std::uint8_t> present(markers, 1);
      if (f >= 5 && f < 20) present[3] = 0;
      if (f >= 5 && f < 15) present[7] = 0;
      if (f >= 25 && f < 33) present[11] = present[12] = present[13] = 0;
      Eigen::VectorXd x_true(shapes);
      for (int i = 0; i < shapes; ++i)
        x_true[i] = std::max(0.0, 0.15 * std::sin(0.2 * f + i));
      Eigen::VectorXd t = S.col(0) + (S.rightCols(shapes).colwise() - S.col(0)) * x_true;
      for (int i = 0; i < t.size(); ++i)
        t[i] += 0.2 * normal(rng);
      ASSERT_EQ(blend.solveFrame(t, present.data(), W, nullptr), solver::SolveError::none);
      for (int k = 0; k < regions; ++k) {
        // the region's problem, written out densely: rows a_q (S_i - S_0) and a_q (t - S_0) for present markers,
        // then sqrt(damping) I against 0 and sqrt(smoothing) I against the previous answer
        test::LsqProblem p;
        p.D = Eigen::MatrixXd::Zero(3 * markers + 2 * shapes, shapes);
        p.r = Eigen::VectorXd::Zero(3 * markers + 2 * shapes);
        p.D.block(3 * markers, 0, shapes, shapes).diagonal().setConstant(std::sqrt(settings.damping));
        p.D.block(3 * markers + shapes, 0, shapes, shapes).diagonal().setConstant(std::sqrt(settings.smoothing));
        p.r.tail(shapes) = std::sqrt(settings.smoothing) * W_previous.col(k);
        for (int q = 0; q < markers; ++q) {
          if (!present[q]) continue;
          for (int d = 0; d < 3; ++d) {
            const int row = 3 * q + d;
            for (int i = 0; i < shapes; ++i)
              p.D(row, i) = A(q, k) * (S(row, i + 1) - S(row, 0));
            p.r[row] = A(q, k) * (t[row] - S(row, 0));
          }
        }
        p.Q = p.D.transpose() * p.D;
        p.c = p.D.transpose() * p.r;
        const AlglibResult reference = alglibSolve(p.Q, p.c, mode);
        ASSERT_GT(reference.termination, 0);
        const double ours = leastSquares(p, W.col(k)), theirs = leastSquares(p, reference.x);
        EXPECT_LE(std::abs(ours - theirs), kRelativeTolerance * theirs)
            << "frame " << f << " region " << k << " mode " << solver::constraintName(mode) << " damping "
            << settings.damping;
      }
      W_previous = W;
    }
  }
}

} // namespace

#endif // MOCAPBLEND_HAVE_ALGLIB
