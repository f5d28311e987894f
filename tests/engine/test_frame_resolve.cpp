// FrameResolve, frameTargets and markerResiduals on the bundled sample project: re-solving one frame gives the
// weights retargetTake() gave that frame; new marker weights change the solve; the residuals are the solver's fit.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/frame_resolve.h"
#include "engine/solve/frame_targets.h"
#include "engine/solve/marker_residuals.h"
#include "engine/solve/retarget.h"
#include "temp_dir.h"

namespace {

struct SampleSolve {
  test_support::TempDir dir;
  engine::Project project;
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  const engine::Take* take = nullptr;
  std::string take_file;

  void load(const engine::RetargetOverrides& overrides = {}) {
    engine::SampleProjectSummary summary;
    ASSERT_TRUE(engine::writeSampleProject(dir / "sample", &summary).ok());
    ASSERT_TRUE(engine::readProject(summary.project, project).ok());
    ASSERT_TRUE(engine::prepareRetarget(project, overrides, cache, setup).ok());
    engine::Status status;
    take_file = project.takes.back().string();
    take = cache.get(project.takes.back(), status);
    ASSERT_NE(take, nullptr) << status.text();
  }
  Eigen::MatrixXd solveTake() {
    Eigen::MatrixXd W(setup.shapeCount() * setup.regionCount(), take->frameCount());
    const engine::WeightSink sink = [&](int first, const Eigen::MatrixXd& chunk) -> std::string {
      W.middleCols(first, chunk.cols()) = chunk;
      return {};
    };
    EXPECT_TRUE(engine::retargetTake(setup, *take, take_file, sink).ok());
    return W;
  }
};

TEST(FrameTargets, StabilizesEveryFrameOfTheTake) {
  SampleSolve s;
  s.load();
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(s.setup, *s.take, s.take_file, targets).ok());
  EXPECT_EQ(targets.frameCount(), s.take->frameCount());
  EXPECT_EQ(targets.markerCount(), s.setup.markerCount());
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  ASSERT_TRUE(targets.frame(0, t, present));
  // Frame 0 of the performance is close to the basis neutral (stabilized, mm): within a few mm everywhere.
  double worst = 0.0;
  for (int q = 0; q < targets.markerCount(); ++q)
    if (present[q]) worst = std::max(worst, (t.segment<3>(3 * q) - s.setup.S.col(0).segment<3>(3 * q)).norm());
  EXPECT_LT(worst, 5.0);
  // The sample occludes a few markers: some frame has a NaN target with its flag off.
  bool any_missing = false;
  for (int f = 0; f < targets.frameCount() && !any_missing; ++f) {
    targets.frame(f, t, present);
    for (int q = 0; q < targets.markerCount(); ++q)
      if (!present[q]) any_missing = std::isnan(t[3 * q]);
  }
  EXPECT_TRUE(any_missing);
}

TEST(FrameResolve, OneFrameEqualsTheWholeTakeSolve) {
  SampleSolve s;
  s.load();
  const Eigen::MatrixXd W = s.solveTake();
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(s.setup, *s.take, s.take_file, targets).ok());
  engine::FrameResolve live;
  ASSERT_EQ(live.setup(s.setup.S, s.setup.A, s.setup.settings, s.setup.solved), "");
  const int shapes = s.setup.shapeCount(), regions = s.setup.regionCount();
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  for (const int f : {1, 120, 200, 377, 599}) {
    ASSERT_TRUE(targets.frame(f, t, present));
    const Eigen::VectorXd previous = W.col(f - 1);
    Eigen::MatrixXd w;
    ASSERT_EQ(live.solve(t, present.data(), &previous, w), solver::SolveError::none);
    ASSERT_EQ(w.rows(), shapes);
    ASSERT_EQ(w.cols(), regions);
    for (int k = 0; k < regions; ++k)
      for (int i = 0; i < shapes; ++i)
        // FrameTargets holds the targets in float (~1e-5 mm on 100 mm): the weights agree to ~1e-6.
        EXPECT_NEAR(w(i, k), W(k * shapes + i, f), 2e-5) << "frame " << f << " region " << k << " shape " << i;
  }
  // New marker weights (everything in region 0) change the solve of a one-sided frame.
  ASSERT_TRUE(targets.frame(200, t, present));
  Eigen::MatrixXd before;
  live.solve(t, present.data(), nullptr, before);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(s.setup.markerCount(), regions);
  A.col(0).setOnes();
  ASSERT_EQ(live.setMarkerWeights(A), "");
  Eigen::MatrixXd after;
  live.solve(t, present.data(), nullptr, after);
  EXPECT_GT((after.col(0) - before.col(0)).cwiseAbs().maxCoeff(), 1e-3);
  // Bad weights are refused and the previous ones stay.
  A(0, 0) = -1.0;
  EXPECT_NE(live.setMarkerWeights(A), "");
  EXPECT_TRUE(live.ready());
}

TEST(MarkerResiduals, GlobalResidualsAreTheSolversFit) {
  SampleSolve s;
  engine::RetargetOverrides global;
  global.mode = engine::SolveMode::global;
  s.load(global);
  ASSERT_EQ(s.setup.regionCount(), 1);
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(s.setup, *s.take, s.take_file, targets).ok());
  solver::BlendSolver solver;
  ASSERT_EQ(solver.setup(s.setup.S, s.setup.A, s.setup.settings), "");
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  ASSERT_TRUE(targets.frame(250, t, present));
  Eigen::MatrixXd W(s.setup.shapeCount(), 1);
  solver::SolveInfo info;
  ASSERT_EQ(solver.solveFrame(t, present.data(), W, &info, false), solver::SolveError::none);
  const Eigen::VectorXf r = engine::markerResiduals(s.setup.S, W, s.setup.A, t, present.data());
  ASSERT_EQ(r.size(), s.setup.markerCount());
  double sum = 0.0;
  int n = 0;
  for (int q = 0; q < r.size(); ++q) {
    if (!present[q]) {
      EXPECT_TRUE(std::isnan(r[q]));
      continue;
    }
    sum += static_cast<double>(r[q]) * r[q];
    ++n;
  }
  EXPECT_NEAR(std::sqrt(sum / n), info.fit_rms, 1e-4 * std::max(1.0, info.fit_rms));
  // Moving one target by 10 mm puts that marker at the top of the heat.
  int q = 0;
  while (!present[q])
    ++q;
  t[3 * q + 2] += 10.0;
  solver.solveFrame(t, present.data(), W, nullptr, false);
  const Eigen::VectorXf moved = engine::markerResiduals(s.setup.S, W, s.setup.A, t, present.data());
  int worst = 0;
  for (int m = 0; m < moved.size(); ++m)
    if (!std::isnan(moved[m]) && moved[m] > moved[worst]) worst = m;
  EXPECT_EQ(worst, q);
  EXPECT_GT(moved[q], 5.0f);
}

} // namespace
