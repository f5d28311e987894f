// BlendSolver: the per-region problem of the paper, validation, missing markers, batches and threads.
#include <gtest/gtest.h>

#include <random>

#include "blend_solver_fixtures.h"
#include "qp_reference.h"
#include "solver/blend_solver.h"

namespace {

using solver::BlendSolver;
using solver::Constraint;
using solver::SolveError;
using solver::SolveInfo;
using solver::SolveStatus;
using test::blendOf;
using test::randomRig;
using test::regionProblem;
using test::Rig;

TEST(BlendSolver, SetupRejectsBadInputWithAMessage) {
  std::mt19937_64 rng(1);
  Rig rig = randomRig(rng, 10, 4, 2);
  BlendSolver solver;
  EXPECT_EQ(solver.setup(rig.S, rig.A, {}), "");
  EXPECT_NE(solver.setup(rig.S.topRows(29), rig.A, {}).find("3 per marker"), std::string::npos);
  EXPECT_NE(solver.setup(rig.S.leftCols(1), rig.A, {}).find("at least one shape"), std::string::npos);
  EXPECT_NE(solver.setup(rig.S, rig.A.topRows(9), {}).find("9 rows"), std::string::npos);
  Rig bad = rig;
  bad.S(4, 2) = std::nan("");
  EXPECT_NE(solver.setup(bad.S, bad.A, {}).find("(4, 2) is not finite"), std::string::npos);
  bad = rig;
  bad.A(3, 1) = -0.5;
  EXPECT_NE(solver.setup(bad.S, bad.A, {}).find("marker 3 in region 1"), std::string::npos);
  solver::Settings settings;
  settings.damping = -1.0;
  EXPECT_NE(solver.setup(rig.S, rig.A, settings).find("damping must be finite and >= 0"), std::string::npos);
  settings = {};
  settings.smoothing = std::numeric_limits<double>::infinity();
  EXPECT_NE(solver.setup(rig.S, rig.A, settings).find("smoothing"), std::string::npos);
}

TEST(BlendSolver, EachRegionSolvesItsWeightedProblem) {
  std::mt19937_64 rng(2);
  const Rig rig = randomRig(rng, 30, 8, 3);
  for (Constraint mode : {Constraint::simplex, Constraint::box}) {
    BlendSolver solver;
    solver::Settings settings;
    settings.constraint = mode;
    ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
    for (int frame = 0; frame < 20; ++frame) {
      Eigen::VectorXd t = rig.S.col(0) + 3.0 * Eigen::VectorXd::Random(rig.S.rows());
      Eigen::MatrixXd W(8, 3);
      SolveInfo info[3];
      ASSERT_EQ(solver.solveFrame(t, nullptr, W, info), SolveError::none);
      for (int k = 0; k < 3; ++k) {
        const test::LsqProblem p = regionProblem(rig, k, t, {});
        EXPECT_EQ(info[k].status, SolveStatus::converged);
        EXPECT_LE(test::kktResidual(p.Q, p.c, W.col(k), mode), 1e-10);
        EXPECT_NEAR(info[k].objective, p.objective(W.col(k)), 1e-9 * p.constant);
        // the brute-force oracle agrees on the weights
        EXPECT_LE((W.col(k) - test::bruteForce(p.Q, p.c, mode)).cwiseAbs().maxCoeff(), 1e-8);
      }
    }
  }
}

TEST(BlendSolver, ATargetExactlyOnAPoseRecoversThatPose) {
  std::mt19937_64 rng(3);
  const Rig rig = randomRig(rng, 20, 6, 1);
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, Eigen::MatrixXd::Ones(20, 1), {}), "");
  Eigen::MatrixXd W(6, 1);
  SolveInfo info;
  ASSERT_EQ(solver.solveFrame(rig.S.col(4), nullptr, W, &info), SolveError::none);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6);
  expected[3] = 1.0;
  EXPECT_LE((W.col(0) - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(info.fit_rms, 1e-6);
  // the neutral pose gives all-zero non-neutral weights
  ASSERT_EQ(solver.solveFrame(rig.S.col(0), nullptr, W, &info), SolveError::none);
  EXPECT_LE(W.col(0).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BlendSolver, ATargetFarOutsideTheHullStaysFeasible) {
  std::mt19937_64 rng(4);
  const Rig rig = randomRig(rng, 20, 6, 1);
  for (Constraint mode : {Constraint::simplex, Constraint::box}) {
    BlendSolver solver;
    solver::Settings settings;
    settings.constraint = mode;
    ASSERT_EQ(solver.setup(rig.S, Eigen::MatrixXd::Ones(20, 1), settings), "");
    // 10x beyond the sum of all deltas
    const Eigen::VectorXd t = rig.S.col(0) + 10.0 * (rig.S.rightCols(6).colwise() - rig.S.col(0)).rowwise().sum();
    Eigen::MatrixXd W(6, 1);
    SolveInfo info;
    ASSERT_EQ(solver.solveFrame(t, nullptr, W, &info), SolveError::none);
    EXPECT_EQ(info.status, SolveStatus::converged);
    EXPECT_GE(W.minCoeff(), 0.0);
    if (mode == Constraint::simplex) {
      EXPECT_NEAR(W.sum(), 1.0, 1e-12);
    } else {
      EXPECT_EQ(W, Eigen::MatrixXd::Ones(6, 1));
    }
  }
}

TEST(BlendSolver, AZeroWeightRegionAndAllMarkersMissingGiveTheNeutral) {
  std::mt19937_64 rng(5);
  Rig rig = randomRig(rng, 12, 5, 2);
  rig.A.col(1).setZero();
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, {}), "");
  const Eigen::VectorXd t = blendOf(rig, Eigen::VectorXd::Constant(5, 0.1));
  Eigen::MatrixXd W(5, 2);
  SolveInfo info[2];
  ASSERT_EQ(solver.solveFrame(t, nullptr, W, info, false), SolveError::none);
  EXPECT_TRUE(W.col(1).allFinite());
  EXPECT_EQ(W.col(1), Eigen::VectorXd::Zero(5));
  EXPECT_EQ(info[1].status, SolveStatus::converged);
  EXPECT_LE((W.col(0) - Eigen::VectorXd::Constant(5, 0.1)).cwiseAbs().maxCoeff(), 1e-9);

  std::vector<std::uint8_t> none(12, 0);
  solver.reset();
  ASSERT_EQ(solver.solveFrame(t, none.data(), W, info), SolveError::none);
  EXPECT_EQ(W, Eigen::MatrixXd::Zero(5, 2));
  EXPECT_EQ(info[0].present_markers, 0);
}

TEST(BlendSolver, MissingMarkersDropOutExactly) {
  std::mt19937_64 rng(6);
  const Rig rig = randomRig(rng, 25, 7, 2);
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, {}), "");
  Eigen::VectorXd t = blendOf(rig, Eigen::VectorXd::Constant(7, 0.08)) + Eigen::VectorXd::Random(75);
  std::vector<std::uint8_t> present(25, 1);
  present[3] = present[10] = present[24] = 0;
  // garbage in the missing markers must not matter
  t.segment<3>(9).setConstant(std::nan(""));
  t.segment<3>(30).setConstant(1e30);
  Eigen::MatrixXd W(7, 2);
  SolveInfo info[2];
  ASSERT_EQ(solver.solveFrame(t, present.data(), W, info), SolveError::none);
  for (int k = 0; k < 2; ++k) {
    const test::LsqProblem p = regionProblem(rig, k, t, present);
    EXPECT_LE(test::kktResidual(p.Q, p.c, W.col(k), Constraint::simplex), 1e-10);
    EXPECT_LE((W.col(k) - test::bruteForce(p.Q, p.c, Constraint::simplex)).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_EQ(info[k].present_markers, 22);
  }
}

TEST(BlendSolver, NonFiniteTargetIsRejected) {
  std::mt19937_64 rng(7);
  const Rig rig = randomRig(rng, 10, 3, 1);
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, {}), "");
  Eigen::VectorXd t = rig.S.col(0);
  t[7] = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd W = Eigen::MatrixXd::Constant(3, 1, 0.25);
  EXPECT_EQ(solver.solveFrame(t, nullptr, W, nullptr), SolveError::non_finite_target);
  EXPECT_EQ(W, Eigen::MatrixXd::Constant(3, 1, 0.25));
}

TEST(BlendSolver, DampingAndSmoothingAreTheDocumentedPenalties) {
  std::mt19937_64 rng(8);
  const Rig rig = randomRig(rng, 15, 4, 1);
  solver::Settings settings;
  settings.damping = 50.0;
  settings.smoothing = 200.0;
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
  const Eigen::Vector4d previous(0.1, 0.0, 0.3, 0.2);
  solver.setPrevious(0, previous);
  const Eigen::VectorXd t = blendOf(rig, Eigen::Vector4d(0.4, 0.2, 0.0, 0.1));
  Eigen::MatrixXd W(4, 1);
  SolveInfo info;
  ASSERT_EQ(solver.solveFrame(t, nullptr, W, &info), SolveError::none);
  // dense reference: stack sqrt(penalty) rows under the weighted markers
  test::LsqProblem p = regionProblem(rig, 0, t, {});
  p.Q.diagonal().array() += settings.damping + settings.smoothing;
  p.c += settings.smoothing * previous;
  p.constant += settings.smoothing * previous.squaredNorm();
  EXPECT_LE((W.col(0) - test::bruteForce(p.Q, p.c, Constraint::simplex)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(info.objective, p.objective(W.col(0)), 1e-9 * p.constant);
}

TEST(BlendSolver, BatchIsBitIdenticalForAnyThreadCountAndMatchesFrameByFrame) {
  std::mt19937_64 rng(9);
  const int markers = 40, shapes = 12, regions = 5, frames = 600;
  const Rig rig = randomRig(rng, markers, shapes, regions);
  Eigen::MatrixXd T(3 * markers, frames);
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> present(markers, frames);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int f = 0; f < frames; ++f) {
    Eigen::VectorXd x(shapes);
    for (int i = 0; i < shapes; ++i)
      x[i] = 0.04 * (1.0 + std::sin(0.01 * f * (i + 1)));
    T.col(f) = blendOf(rig, x) + 0.05 * Eigen::VectorXd::Random(3 * markers);
    for (int q = 0; q < markers; ++q)
      present(q, f) = uniform(rng) > 0.05;
  }
  solver::Settings settings;
  settings.smoothing = 1.0;
  auto run = [&](int threads) {
    BlendSolver solver;
    EXPECT_EQ(solver.setup(rig.S, rig.A, settings), "");
    Eigen::MatrixXd W(shapes * regions, frames);
    std::vector<SolveInfo> info(static_cast<size_t>(frames) * regions);
    // two calls: the warm start carries across calls
    EXPECT_EQ(solver.solveFrames(T.leftCols(300), present.leftCols(300), W.leftCols(300), info.data(), threads),
              SolveError::none);
    EXPECT_EQ(solver.solveFrames(T.rightCols(300), present.rightCols(300), W.rightCols(300),
                                 info.data() + 300 * regions, threads),
              SolveError::none);
    for (const auto& i : info)
      EXPECT_EQ(i.status, SolveStatus::converged);
    return W;
  };
  const Eigen::MatrixXd one = run(1), two = run(2), seven = run(7);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, seven);

  BlendSolver single;
  ASSERT_EQ(single.setup(rig.S, rig.A, settings), "");
  Eigen::MatrixXd W(shapes, regions);
  for (int f = 0; f < frames; ++f) {
    ASSERT_EQ(single.solveFrame(T.col(f), present.col(f).data(), W, nullptr), SolveError::none);
    for (int k = 0; k < regions; ++k)
      ASSERT_EQ(W.col(k), one.col(f).segment(k * shapes, shapes)) << "frame " << f;
  }
}

TEST(BlendSolver, WarmAndColdAgreeOnASmoothTake) {
  std::mt19937_64 rng(10);
  const Rig rig = randomRig(rng, 85, 53, 4);
  BlendSolver warm, cold;
  ASSERT_EQ(warm.setup(rig.S, rig.A, {}), "");
  ASSERT_EQ(cold.setup(rig.S, rig.A, {}), "");
  Eigen::MatrixXd Ww(53, 4), Wc(53, 4);
  SolveInfo iw[4], ic[4];
  int warm_iterations = 0, cold_iterations = 0;
  for (int f = 0; f < 100; ++f) {
    Eigen::VectorXd x(53);
    for (int i = 0; i < 53; ++i)
      x[i] = std::max(0.0, 0.03 * std::sin(0.05 * f + i));
    const Eigen::VectorXd t = blendOf(rig, x) + 0.01 * Eigen::VectorXd::Random(255);
    ASSERT_EQ(warm.solveFrame(t, nullptr, Ww, iw, true), SolveError::none);
    ASSERT_EQ(cold.solveFrame(t, nullptr, Wc, ic, false), SolveError::none);
    EXPECT_LE((Ww - Wc).cwiseAbs().maxCoeff(), 1e-9) << "frame " << f;
    for (int k = 0; k < 4; ++k) {
      warm_iterations += iw[k].iterations;
      cold_iterations += ic[k].iterations;
    }
  }
  // the point of warm starting: far fewer active-set iterations
  EXPECT_LT(warm_iterations * 3, cold_iterations);
}

} // namespace

// Localized shapes and region masks with zeros: every region's QP leaves out the shapes that move none of its
// weighted markers. The answer must still satisfy the KKT conditions of the full problem over all shapes (checked
// on the dense problem written out independently), with those shapes at 0; with smoothing the QP keeps every shape.
//
//   markers 0..11 | 12..23        region 0 weighs markers 0..13, region 1 markers 10..23
//   shapes  0..2 move markers 0..9 only, shapes 3..5 markers 14..23 only, shape 6 moves all of them
TEST(BlendSolver, ShapesOutsideARegionStayAtZeroAndTheFullProblemIsSolved) {
  std::mt19937_64 rng(12);
  const int markers = 24, shapes = 7;
  Rig rig = randomRig(rng, markers, shapes, 2);
  for (int q = 0; q < markers; ++q)
    for (int i = 0; i < shapes; ++i) {
      const bool moves = i == 6 || (i < 3 && q < 10) || (i >= 3 && i < 6 && q >= 14);
      if (!moves) rig.S.block<3, 1>(3 * q, i + 1) = rig.S.block<3, 1>(3 * q, 0);
    }
  for (int q = 0; q < markers; ++q) {
    rig.A(q, 0) = q < 14 ? 0.5 + 0.5 * rig.A(q, 0) : 0.0;
    rig.A(q, 1) = q >= 10 ? 0.5 + 0.5 * rig.A(q, 1) : 0.0;
  }
  const Eigen::VectorXd truth = (Eigen::VectorXd(shapes) << 0.2, 0.0, 0.1, 0.15, 0.05, 0.0, 0.2).finished();
  for (Constraint mode : {Constraint::simplex, Constraint::box}) {
    for (int variant = 0; variant < 3; ++variant) {
      solver::Settings settings;
      settings.constraint = mode;
      settings.damping = variant == 1 ? 0.5 : 0.0;
      settings.smoothing = variant == 2 ? 2.0 : 0.0;
      BlendSolver solver;
      ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
      // a warm start with weight on shapes the regions cannot see
      solver.setPrevious(0, Eigen::VectorXd::Constant(shapes, 0.1));
      solver.setPrevious(1, Eigen::VectorXd::Constant(shapes, 0.1));
      if (variant != 2) {
        EXPECT_EQ(solver.previous(0).segment(3, 3), Eigen::VectorXd::Zero(3)); // region 0 cannot see shapes 3..5
        EXPECT_EQ(solver.previous(1).head(3), Eigen::VectorXd::Zero(3));
      }
      for (int frame = 0; frame < 6; ++frame) {
        const Eigen::VectorXd anchor0 = solver.previous(0), anchor1 = solver.previous(1);
        const Eigen::VectorXd t = blendOf(rig, truth) + 0.5 * Eigen::VectorXd::Random(3 * markers);
        Eigen::MatrixXd W(shapes, 2);
        SolveInfo info[2];
        ASSERT_EQ(solver.solveFrame(t, nullptr, W, info), SolveError::none);
        for (int k = 0; k < 2; ++k) {
          test::LsqProblem p = regionProblem(rig, k, t, {});
          p.Q.diagonal().array() += settings.damping + settings.smoothing;
          p.c += settings.smoothing * (k == 0 ? anchor0 : anchor1);
          p.constant += settings.smoothing * (k == 0 ? anchor0 : anchor1).squaredNorm();
          const std::string what = std::string(solver::constraintName(mode)) + " variant " + std::to_string(variant) +
                                   " frame " + std::to_string(frame) + " region " + std::to_string(k);
          EXPECT_EQ(info[k].status, SolveStatus::converged) << what;
          EXPECT_LE(test::kktResidual(p.Q, p.c, W.col(k), mode), 1e-10) << what;
          EXPECT_NEAR(info[k].objective, p.objective(W.col(k)), 1e-9 * p.constant) << what;
          if (variant != 2) {
            const Eigen::VectorXd unseen = k == 0 ? W.col(k).segment(3, 3) : W.col(k).head(3);
            EXPECT_EQ(unseen, Eigen::VectorXd::Zero(3)) << what;
          }
        }
      }
    }
  }
}
