// The studio's background jobs (BackgroundJob and the workers over it: SolveJob, ExportJob, TakePreview,
// MaskAutosave), without a window: a cancelled run's result is dropped, wait() returns once the run is over, the
// worker's state survives between runs, the solve is retargetTake()'s bit for bit, and failures name the file.
// No assertion depends on how long anything takes.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <fstream>
#include <future>
#include <optional>

#include "background_job.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"
#include "export_job.h"
#include "mask_autosave.h"
#include "solve_job.h"
#include "studio_test_support.h"
#include "take_preview.h"
#include "temp_dir.h"
#include "ui_wake.h"

namespace {

using test_support::kJobWaitSeconds;

// A run that blocks until the test releases it, then reports whether it saw the cancel.
struct Gate {
  std::promise<void> open;
  std::shared_future<void> opened = open.get_future().share();
};

TEST(BackgroundJob, WaitReturnsOnceTheRunIsOverWithItsResult) {
  studio::BackgroundJob<int> job;
  Gate gate;
  ASSERT_TRUE(job.start([opened = gate.opened](studio::BackgroundJob<int>::Context& context) {
    context.setProgress(0.5);
    opened.wait();
    return 42;
  }));
  EXPECT_TRUE(job.running());
  EXPECT_FALSE(job.start([](studio::BackgroundJob<int>::Context&) { return 0; })) << "one run at a time";
  EXPECT_FALSE(job.wait(0.0)) << "still blocked on the gate";
  int result = 0;
  EXPECT_FALSE(job.takeResult(result));
  gate.open.set_value();
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  EXPECT_FALSE(job.running());
  EXPECT_EQ(job.progress(), 1.0);
  ASSERT_TRUE(job.takeResult(result));
  EXPECT_EQ(result, 42);
  EXPECT_FALSE(job.takeResult(result)) << "taken once";
  EXPECT_TRUE(job.wait(0.0)) << "nothing runs";
}

TEST(BackgroundJob, ACancelledRunsResultIsDropped) {
  studio::BackgroundJob<bool> job;
  Gate gate;
  job.start([opened = gate.opened](studio::BackgroundJob<bool>::Context& context) {
    opened.wait();
    return context.cancelled();
  });
  job.cancel(); // mid-run: the function is blocked on the gate
  gate.open.set_value();
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  bool saw_cancel = false;
  EXPECT_FALSE(job.takeResult(saw_cancel)) << "the cancelled run's result is dropped";
  // A finished result not taken yet is dropped by a cancel too; the next run is not cancelled.
  job.start([](studio::BackgroundJob<bool>::Context& context) { return context.cancelled(); });
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  job.cancel();
  EXPECT_FALSE(job.takeResult(saw_cancel));
  job.restart([](studio::BackgroundJob<bool>::Context& context) { return context.cancelled(); });
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  ASSERT_TRUE(job.takeResult(saw_cancel));
  EXPECT_FALSE(saw_cancel);
}

TEST(BackgroundJob, TheWorkersStateIsKeptBetweenRunsAndTheUiIsWoken) {
  static std::atomic<int> wakes{0};
  wakes = 0;
  studio::setUiWakeHandler([] { ++wakes; });
  struct Counter {
    int runs = 0;
  };
  studio::BackgroundJob<int, Counter> job;
  for (int run = 1; run <= 3; ++run) {
    job.start([](studio::BackgroundJob<int, Counter>::Context& context) { return ++context.state().runs; });
    ASSERT_TRUE(job.wait(kJobWaitSeconds));
    int runs = 0;
    ASSERT_TRUE(job.takeResult(runs));
    EXPECT_EQ(runs, run);
    EXPECT_EQ(wakes.load(), run) << "each finished run wakes the UI loop once";
  }
  studio::setUiWakeHandler(nullptr);
}

// The bundled sample, read, with the set-up `mocapblend retarget` makes of it.
struct Sample {
  test_support::TempDir dir;
  engine::Project project;
  engine::TakeCache cache;
  engine::RetargetSetup setup;

  Sample() {
    EXPECT_TRUE(engine::readProject(test_support::writeSample(dir), project).ok());
    EXPECT_TRUE(engine::prepareRetarget(project, {}, cache, setup).ok());
  }
};

TEST(SolveJob, SolvesTheTakeAsRetargetTakeDoesAndKeepsItsTargets) {
  Sample s;
  engine::Status status;
  const engine::Take* take = s.cache.get(s.project.takes.front(), status);
  ASSERT_NE(take, nullptr) << status.text();
  Eigen::MatrixXd expected;
  engine::RetargetSummary expected_summary;
  ASSERT_TRUE(engine::retargetTake(
                  s.setup, *take, s.project.takes.front().string(),
                  [&](int first, const Eigen::MatrixXd& W) {
                    expected.conservativeResize(W.rows(), first + W.cols());
                    expected.middleCols(first, W.cols()) = W;
                    return engine::Status::success();
                  },
                  &expected_summary)
                  .ok());

  studio::SolveJob job;
  // Without live marker weights the job solves the project as saved, as the command line does.
  job.start(s.project, 0, Eigen::MatrixXf(), {}, {}, 7, false);
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  studio::SolveResult first;
  ASSERT_TRUE(job.takeResult(first));
  ASSERT_TRUE(first.status.ok()) << first.status.text();
  EXPECT_EQ(first.mask_revision, 7u);
  EXPECT_EQ(first.frame_count, take->frameCount());
  const Eigen::MatrixXf weights = expected.cast<float>();
  ASSERT_EQ(first.weights.rows(), weights.rows());
  ASSERT_EQ(first.weights.cols(), weights.cols());
  EXPECT_EQ(std::memcmp(first.weights.data(), weights.data(), static_cast<size_t>(weights.size()) * sizeof(float)), 0);
  EXPECT_EQ(first.summary.unsolved_frame_indices, expected_summary.unsolved_frame_indices);
  EXPECT_EQ(first.summary.mean_fit_rms, expected_summary.mean_fit_rms);
  EXPECT_EQ(first.head_rms.size(), expected_summary.head_rms.size());
  ASSERT_NE(first.targets, nullptr);
  EXPECT_EQ(first.targets->frameCount(), take->frameCount());

  // Only the masks changed: the basis and the take's stabilized targets are reused, not stabilized again.
  job.start(s.project, 0, s.setup.A.cast<float>(), s.setup.region_names, s.setup.solved, 8, true);
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  studio::SolveResult second;
  ASSERT_TRUE(job.takeResult(second));
  ASSERT_TRUE(second.status.ok()) << second.status.text();
  EXPECT_EQ(second.targets, first.targets) << "the same targets, shared";
  // A basis edit (no reuse) stabilizes again.
  job.start(s.project, 0, s.setup.A.cast<float>(), s.setup.region_names, s.setup.solved, 9, false);
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  studio::SolveResult third;
  ASSERT_TRUE(job.takeResult(third));
  EXPECT_NE(third.targets, first.targets);
}

TEST(SolveJob, ACancelledOrRestartedSolveIsDropped) {
  Sample s;
  studio::SolveJob job;
  job.start(s.project, 0, Eigen::MatrixXf(), {}, {}, 1, false);
  job.cancel(); // waits for the worker; whether it was mid-run or done, its result is gone
  EXPECT_FALSE(job.running());
  studio::SolveResult result;
  EXPECT_FALSE(job.takeResult(result));
  // A start while a solve runs cancels it: only the last one's result arrives.
  job.start(s.project, 0, Eigen::MatrixXf(), {}, {}, 2, false);
  job.start(s.project, 1, Eigen::MatrixXf(), {}, {}, 3, true);
  EXPECT_EQ(job.started(), 3u);
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  ASSERT_TRUE(job.takeResult(result));
  EXPECT_EQ(result.mask_revision, 3u);
  EXPECT_EQ(result.take_file, s.project.takes[1]);
  EXPECT_FALSE(job.takeResult(result));
}

TEST(SolveJob, AMissingTakeIsAnErrorNamingIt) {
  Sample s;
  s.project.takes = {s.dir / "gone.c3d"};
  studio::SolveJob job;
  job.start(s.project, 0, Eigen::MatrixXf(), {}, {}, 1, false);
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  studio::SolveResult result;
  ASSERT_TRUE(job.takeResult(result));
  EXPECT_FALSE(result.status.ok());
  EXPECT_NE(result.status.text().find("gone.c3d"), std::string::npos) << result.status.text();
}

TEST(ExportJob, WritesTheTakeAndNamesTheFileItCouldNotWriteOrRead) {
  Sample s;
  auto setup = std::make_shared<const engine::RetargetSetup>(s.setup);
  studio::ExportJob job;
  EXPECT_FALSE(job.start(s.project, nullptr, {}, s.project.takes.front(), s.dir / "w.csv")) << "nothing solved";
  const std::filesystem::path out = s.dir / "weights.csv";
  ASSERT_TRUE(job.start(s.project, setup, {}, s.project.takes.front(), out));
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  studio::ExportResult result;
  ASSERT_TRUE(job.takeResult(result));
  ASSERT_TRUE(result.status.ok()) << result.status.text();
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_EQ(job.progress(), 1.0);
  // An output folder that is a file: the error names the output.
  std::ofstream(s.dir / "plain") << "x";
  const std::filesystem::path bad_out = s.dir / "plain" / "weights.csv";
  ASSERT_TRUE(job.start(s.project, setup, {}, s.project.takes.front(), bad_out));
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  ASSERT_TRUE(job.takeResult(result));
  EXPECT_FALSE(result.status.ok());
  EXPECT_NE(result.status.text().find(bad_out.string()), std::string::npos) << result.status.text();
  // A take that is gone: the error names the take.
  const std::filesystem::path gone = s.dir / "gone.c3d";
  ASSERT_TRUE(job.start(s.project, setup, {}, gone, out));
  ASSERT_TRUE(job.wait(kJobWaitSeconds));
  ASSERT_TRUE(job.takeResult(result));
  EXPECT_FALSE(result.status.ok());
  EXPECT_NE(result.status.text().find(gone.string()), std::string::npos) << result.status.text();
}

TEST(TakePreview, ReadsATakeOnceAndNamesTheFileItCouldNotRead) {
  Sample s;
  studio::TakePreview preview;
  const std::filesystem::path training = s.project.basis_neutral.take;
  preview.request(training);
  preview.wait();
  EXPECT_FALSE(preview.loading());
  const engine::Take* take = preview.get(training);
  ASSERT_NE(take, nullptr) << preview.status(training).text();
  EXPECT_GT(take->frameCount(), 0);
  EXPECT_TRUE(preview.status(training).ok());
  preview.request(training); // read already: nothing starts
  EXPECT_FALSE(preview.loading());
  EXPECT_EQ(preview.get(training), take);

  const std::filesystem::path gone = s.dir / "gone.trc";
  preview.request(gone);
  preview.wait();
  EXPECT_EQ(preview.get(gone), nullptr);
  EXPECT_NE(preview.status(gone).text().find(gone.string()), std::string::npos) << preview.status(gone).text();
  preview.clear();
  EXPECT_EQ(preview.get(training), nullptr);
  EXPECT_TRUE(preview.status(gone).ok());
}

TEST(MaskAutosave, WritesTheRecoveryAndNamesTheFileItCouldNotWrite) {
  test_support::TempDir dir;
  engine::MaskSet masks;
  masks.region_names = {"left", "right"};
  masks.image = engine::MaskImage(8, 8, 2, 0.5f);
  studio::MaskAutosave autosave;
  EXPECT_FALSE(autosave.takeResult().has_value()) << "nothing written yet";
  ASSERT_TRUE(autosave.start(dir / "recovery" / "masks.bin", dir / "project.json", masks));
  ASSERT_TRUE(autosave.wait(kJobWaitSeconds));
  std::optional<engine::Status> result = autosave.takeResult();
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->ok()) << result->text();
  EXPECT_FALSE(autosave.takeResult().has_value()) << "taken once";

  std::ofstream(dir / "plain") << "x";
  const std::filesystem::path bad = dir / "plain" / "masks.bin";
  ASSERT_TRUE(autosave.start(bad, dir / "project.json", masks));
  ASSERT_TRUE(autosave.wait(kJobWaitSeconds));
  result = autosave.takeResult();
  ASSERT_TRUE(result.has_value());
  EXPECT_FALSE(result->ok());
  // The failure names where it could not write: the folder that cannot be made (a plain file stands there).
  EXPECT_NE(result->text().find(bad.parent_path().string()), std::string::npos) << result->text();
}

} // namespace
