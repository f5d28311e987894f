// BlendSolver: the shapes each region may use (region influence) and regularization relative to each region's
// data term (the same damping and smoothing on any region size and in any unit).
#include <gtest/gtest.h>

#include <random>

#include "blend_solver_fixtures.h"
#include "solver/blend_solver.h"

namespace {

using solver::BlendSolver;
using solver::Constraint;
using solver::Regularization;
using solver::ShapeMask;
using solver::SolveError;
using solver::SolveInfo;
using test::blendOf;
using test::randomRig;
using test::Rig;

// Solves `frames` noisy frames of a fixed truth, warm-started frame to frame; returns (#shapes*#regions) by #frames.
Eigen::MatrixXd solveSequence(const Rig& rig, const solver::Settings& settings, const ShapeMask& allowed,
                              const Eigen::VectorXd& truth, int frames, double scale = 1.0) {
  BlendSolver solver;
  EXPECT_EQ(solver.setup(scale * rig.S, rig.A, settings, allowed), "");
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0.0, 0.4);
  const int shapes = static_cast<int>(rig.S.cols() - 1), regions = static_cast<int>(rig.A.cols());
  Eigen::MatrixXd T(rig.S.rows(), frames);
  for (int f = 0; f < frames; ++f) {
    T.col(f) = blendOf(rig, truth);
    for (Eigen::Index i = 0; i < T.rows(); ++i)
      T(i, f) += noise(rng);
  }
  Eigen::MatrixXd W(shapes * regions, frames);
  EXPECT_EQ(solver.solveFrames(scale * T, ShapeMask(), W, nullptr, 1), SolveError::none);
  return W;
}

TEST(BlendSolverRegions, AShapeARegionMayNotUseStaysAtZeroEvenWithSmoothing) {
  std::mt19937_64 rng(3);
  const int markers = 16, shapes = 5;
  const Rig rig = randomRig(rng, markers, shapes, 2);
  const Eigen::VectorXd truth = (Eigen::VectorXd(shapes) << 0.3, 0.1, 0.2, 0.0, 0.25).finished();
  ShapeMask allowed = ShapeMask::Ones(shapes, 2);
  allowed(0, 1) = 0; // region 1 may not use shape 0, region 0 not shape 4
  allowed(4, 0) = 0;
  for (double smoothing : {0.0, 0.5}) {
    solver::Settings settings;
    settings.smoothing = smoothing;
    const Eigen::MatrixXd W = solveSequence(rig, settings, allowed, truth, 8);
    EXPECT_EQ(W.row(4).cwiseAbs().maxCoeff(), 0.0) << "smoothing " << smoothing;
    EXPECT_EQ(W.row(shapes + 0).cwiseAbs().maxCoeff(), 0.0) << "smoothing " << smoothing;
    // the allowed shapes still take weight
    EXPECT_GT(W.row(0).maxCoeff(), 0.1);
    EXPECT_GT(W.row(shapes + 4).maxCoeff(), 0.1);

    // one frame: the same weights as a solve of region 1 on a basis without shape 0 at all
    Rig reduced = rig;
    reduced.S = Eigen::MatrixXd(rig.S.rows(), shapes);
    reduced.S << rig.S.col(0), rig.S.rightCols(shapes - 1);
    reduced.A = rig.A.col(1);
    BlendSolver full, alone;
    ASSERT_EQ(full.setup(rig.S, rig.A, settings, allowed), "");
    ASSERT_EQ(alone.setup(reduced.S, reduced.A, settings), "");
    const Eigen::VectorXd t = blendOf(rig, truth);
    Eigen::MatrixXd Wf(shapes, 2), Wa(shapes - 1, 1);
    ASSERT_EQ(full.solveFrame(t, nullptr, Wf, nullptr), SolveError::none);
    ASSERT_EQ(alone.solveFrame(t, nullptr, Wa, nullptr), SolveError::none);
    EXPECT_LE((Wf.col(1).tail(shapes - 1) - Wa.col(0)).cwiseAbs().maxCoeff(), 1e-12) << "smoothing " << smoothing;
  }
}

TEST(BlendSolverRegions, EveryShapeAllowedGivesTheWeightsOfNoMaskBitForBit) {
  std::mt19937_64 rng(4);
  const Rig rig = randomRig(rng, 12, 6, 3);
  const Eigen::VectorXd truth = Eigen::VectorXd::Constant(6, 0.1);
  solver::Settings settings;
  settings.damping = 0.3;
  settings.smoothing = 1.5;
  const Eigen::MatrixXd none = solveSequence(rig, settings, {}, truth, 10);
  const Eigen::MatrixXd all = solveSequence(rig, settings, ShapeMask::Ones(6, 3), truth, 10);
  EXPECT_EQ((none - all).cwiseAbs().maxCoeff(), 0.0);
}

TEST(BlendSolverRegions, SetupRejectsAMaskOfTheWrongSize) {
  std::mt19937_64 rng(5);
  const Rig rig = randomRig(rng, 8, 4, 2);
  BlendSolver solver;
  EXPECT_NE(solver.setup(rig.S, rig.A, {}, ShapeMask::Ones(3, 2)).find("expected #shapes (4) by #regions (2)"),
            std::string::npos);
}

// Takes in cm instead of mm: S and t scaled by 10 (weights are unitless, the data term grows by 100).
TEST(BlendSolverRegions, RelativeRegularizationGivesTheSameWeightsInAnyUnit) {
  std::mt19937_64 rng(6);
  const Rig rig = randomRig(rng, 14, 5, 2);
  const Eigen::VectorXd truth = (Eigen::VectorXd(5) << 0.4, 0.0, 0.2, 0.1, 0.0).finished();
  for (Constraint constraint : {Constraint::simplex, Constraint::box}) {
    solver::Settings settings;
    settings.constraint = constraint;
    settings.damping = 0.05;
    settings.smoothing = 0.5;
    settings.regularization = Regularization::relative;
    const Eigen::MatrixXd mm = solveSequence(rig, settings, {}, truth, 12, 1.0);
    const Eigen::MatrixXd cm = solveSequence(rig, settings, {}, truth, 12, 0.1);
    EXPECT_LE((mm - cm).cwiseAbs().maxCoeff(), 1e-10) << solver::constraintName(constraint);
    // the absolute convention does not have this property: the same numbers weigh 100 times more in cm
    settings.regularization = Regularization::absolute;
    settings.damping = 50.0;
    const Eigen::MatrixXd mm_abs = solveSequence(rig, settings, {}, truth, 12, 1.0);
    const Eigen::MatrixXd cm_abs = solveSequence(rig, settings, {}, truth, 12, 0.1);
    EXPECT_GT((mm_abs - cm_abs).cwiseAbs().maxCoeff(), 0.01) << solver::constraintName(constraint);
  }
}

// A region that weighs every marker three times over (the same face, three times the markers) has three times the
// data term: relative regularization scales with it, so the weights do not change.
TEST(BlendSolverRegions, RelativeRegularizationGivesTheSameWeightsOnALargerRegion) {
  std::mt19937_64 rng(7);
  const Rig rig = randomRig(rng, 10, 4, 1);
  Rig tripled;
  tripled.S.resize(3 * rig.S.rows(), rig.S.cols());
  tripled.S << rig.S, rig.S, rig.S;
  tripled.A.resize(3 * rig.A.rows(), 1);
  tripled.A << rig.A, rig.A, rig.A;
  solver::Settings settings;
  settings.damping = 0.2;
  settings.regularization = Regularization::relative;
  BlendSolver small, large;
  ASSERT_EQ(small.setup(rig.S, rig.A, settings), "");
  ASSERT_EQ(large.setup(tripled.S, tripled.A, settings), "");
  for (Eigen::Index a = 0; a < large.damping(0).size(); ++a)
    EXPECT_NEAR(large.damping(0)[a], 3.0 * small.damping(0)[a], 1e-9 * large.damping(0)[a]);
  const Eigen::VectorXd t = blendOf(rig, Eigen::VectorXd::Constant(4, 0.2)) + Eigen::VectorXd::Random(rig.S.rows());
  Eigen::VectorXd t3(3 * t.size());
  t3 << t, t, t;
  Eigen::MatrixXd Ws(4, 1), Wl(4, 1);
  SolveInfo is, il;
  ASSERT_EQ(small.solveFrame(t, nullptr, Ws, &is), SolveError::none);
  ASSERT_EQ(large.solveFrame(t3, nullptr, Wl, &il), SolveError::none);
  EXPECT_LE((Ws - Wl).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(is.fit_rms, il.fit_rms, 1e-9); // the residual is an RMS: the same on both
}

// The penalty of shape i is the value times its data term G_ii: a damping of 1 on a shape that alone explains the
// motion halves its weight (min (1 - x)^2 g + g x^2 gives x = 1/2).
TEST(BlendSolverRegions, ADampingOfOneHalvesALoneShapesWeight) {
  Rig rig;
  const int markers = 4;
  rig.S = Eigen::MatrixXd::Zero(3 * markers, 2);
  for (int q = 0; q < markers; ++q)
    rig.S(3 * q + 1, 1) = 2.0; // one shape moving every marker 2 mm up
  rig.A = Eigen::MatrixXd::Ones(markers, 1);
  solver::Settings settings;
  settings.damping = 1.0;
  settings.regularization = Regularization::relative;
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
  ASSERT_EQ(solver.damping(0).size(), 1);
  EXPECT_DOUBLE_EQ(solver.damping(0)[0], 4.0 * markers);
  Eigen::MatrixXd W(1, 1);
  SolveInfo info;
  ASSERT_EQ(solver.solveFrame(rig.S.col(1), nullptr, W, &info), SolveError::none);
  EXPECT_NEAR(W(0, 0), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(info.marker_weight, markers);
}

// Relative smoothing is the same filter for a shape that moves one marker a little (an eyelid) and for one that
// moves every marker a lot (the jaw): after a step, each moves 1/(1 + s) of the way per frame.
TEST(BlendSolverRegions, RelativeSmoothingIsTheSameFilterForSmallAndLargeShapes) {
  Rig rig;
  const int markers = 6;
  rig.S = Eigen::MatrixXd::Zero(3 * markers, 3);
  rig.S(1, 1) = 0.5; // shape 1: marker 0 up by 0.5 mm
  for (int q = 1; q < markers; ++q)
    rig.S(3 * q + 2, 2) = 12.0; // shape 2: the other markers forward by 12 mm
  rig.A = Eigen::MatrixXd::Ones(markers, 1);
  solver::Settings settings;
  settings.smoothing = 1.0;
  settings.constraint = Constraint::box;
  settings.regularization = Regularization::relative;
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
  const Eigen::VectorXd step = blendOf(rig, Eigen::Vector2d(0.8, 0.8));
  Eigen::MatrixXd W(2, 1);
  for (double expected : {0.4, 0.6, 0.7}) {
    ASSERT_EQ(solver.solveFrame(step, nullptr, W, nullptr), SolveError::none);
    EXPECT_NEAR(W(0, 0), expected, 1e-9);
    EXPECT_NEAR(W(1, 0), expected, 1e-9);
  }
}

TEST(BlendSolverRegions, ARegionThatWeighsNoMarkerSaysSo) {
  std::mt19937_64 rng(8);
  Rig rig = randomRig(rng, 6, 3, 2);
  rig.A.col(1).setZero();
  solver::Settings settings;
  settings.smoothing = 1.0;
  settings.regularization = Regularization::relative;
  BlendSolver solver;
  ASSERT_EQ(solver.setup(rig.S, rig.A, settings), "");
  EXPECT_TRUE(solver.regionShapes(1).empty()) << "no weighted marker: nothing to solve";
  Eigen::MatrixXd W(3, 2);
  SolveInfo info[2];
  ASSERT_EQ(solver.solveFrame(blendOf(rig, Eigen::VectorXd::Constant(3, 0.2)), nullptr, W, info), SolveError::none);
  EXPECT_GT(info[0].marker_weight, 0.0);
  EXPECT_EQ(info[1].marker_weight, 0.0);
  EXPECT_EQ(W.col(1), Eigen::VectorXd::Zero(3));
}

} // namespace
