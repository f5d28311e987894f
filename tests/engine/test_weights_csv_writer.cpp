// writeWeightsCsv (batch writes CSV from a solve held in memory) against retargetToCsv (streamed) on the bundled
// sample: byte for byte the same file.
#include <gtest/gtest.h>

#include "engine/export/weights_csv_writer.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "temp_dir.h"

namespace {

TEST(WeightsCsv, EqualsTheStreamedCsvByteForByte) {
  test_support::TempDir dir;
  engine::SampleProjectSummary summary;
  ASSERT_TRUE(engine::writeSampleProject(dir / "sample", &summary).ok());
  engine::Project project;
  ASSERT_TRUE(engine::readProject(summary.project, project).ok());
  for (const auto mode : {engine::SolveMode::localized, engine::SolveMode::global}) {
    engine::RetargetOverrides overrides;
    overrides.mode = mode;
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    ASSERT_TRUE(engine::prepareRetarget(project, overrides, cache, setup).ok());
    engine::Status status;
    const engine::Take* take = cache.get(project.takes.front(), status);
    ASSERT_NE(take, nullptr) << status.text();
    ASSERT_TRUE(engine::retargetToCsv(setup, *take, "take", dir / "streamed.csv").ok());
    engine::TakeWeights weights;
    ASSERT_TRUE(engine::solveTakeWeights(setup, project, *take, "take", weights).ok());
    ASSERT_TRUE(engine::writeWeightsCsv(dir / "memory.csv", weights).ok());
    const std::string streamed = test_support::readText(dir / "streamed.csv");
    EXPECT_GT(streamed.size(), 10000u);
    EXPECT_EQ(test_support::readText(dir / "memory.csv"), streamed) << engine::solveModeName(mode);
  }
}

} // namespace
