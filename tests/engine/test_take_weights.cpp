// TakeWeights and RegionRig on the bundled sample project: the in-memory solve equals the streamed one, unsolved
// frames are listed, and the region-split deltas sum back to the rig's shapes.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "temp_dir.h"

namespace {

struct SampleProject {
  test_support::TempDir dir;
  engine::Project project;
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  const engine::Take* take = nullptr;

  SampleProject() {
    engine::SampleProjectSummary summary;
    EXPECT_TRUE(engine::writeSampleProject(dir / "sample", &summary).ok());
    EXPECT_TRUE(engine::readProject(summary.project, project).ok());
    EXPECT_TRUE(engine::prepareRetarget(project, {}, cache, setup).ok());
    engine::Status status;
    take = cache.get(project.takes.back(), status);
    EXPECT_NE(take, nullptr) << status.text();
  }
};

TEST(TakeWeights, EqualsTheStreamedSolveWithItsMetadata) {
  SampleProject s;
  ASSERT_NE(s.take, nullptr);
  Eigen::MatrixXd streamed(s.setup.shapeCount() * s.setup.regionCount(), s.take->frameCount());
  ASSERT_TRUE(engine::retargetTake(s.setup, *s.take, "take", [&](int first, const Eigen::MatrixXd& W) {
                streamed.middleCols(first, W.cols()) = W;
                return std::string();
              }).ok());

  engine::TakeWeights weights;
  ASSERT_TRUE(engine::solveTakeWeights(s.setup, s.project, *s.take, "take", weights).ok());
  EXPECT_EQ(weights.frameCount(), s.take->frameCount());
  EXPECT_EQ(weights.regionCount(), 4);
  EXPECT_EQ(weights.shapeCount(), s.setup.shapeCount());
  EXPECT_EQ(weights.rate, s.take->rate);
  EXPECT_EQ(weights.first_frame, s.take->first_frame);
  EXPECT_EQ(weights.project_file, s.project.file.string());
  EXPECT_EQ(weights.W, streamed);
  EXPECT_EQ(weights.weight(2, 3, 10), streamed(2 * weights.shapeCount() + 3, 10));
  EXPECT_EQ(weights.summary.frames, s.take->frameCount());
  EXPECT_EQ(static_cast<int>(weights.summary.unsolved_frame_indices.size()), weights.summary.unsolved_frames);
}

TEST(TakeWeights, ListsTheFramesItCouldNotSolve) {
  SampleProject s;
  ASSERT_NE(s.take, nullptr);
  engine::Take broken = *s.take;
  // hide every head marker in frames 5 and 7: they cannot be stabilized
  for (const auto& head : s.setup.head_markers)
    for (int q = 0; q < broken.markerCount(); ++q)
      if (broken.labels[q] == head)
        for (int frame : {5, 7})
          broken.positions.block<3, 1>(3 * q, frame).setConstant(NAN);
  engine::TakeWeights weights;
  ASSERT_TRUE(engine::solveTakeWeights(s.setup, s.project, broken, "broken", weights).ok());
  EXPECT_EQ(weights.summary.unsolved_frame_indices, (std::vector<int>{5, 7}));
  EXPECT_EQ(weights.W.col(5), weights.W.col(4)); // an unsolved frame repeats the previous one
}

TEST(RegionRig, RegionDeltasSumToTheShapeDelta) {
  SampleProject s;
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::localized, rig).ok());
  ASSERT_EQ(rig.regionCount(), 4);
  ASSERT_EQ(rig.region_weights.rows(), rig.rig.vertexCount());
  const int shape = 0;
  engine::Mesh::RowsX3f sum = engine::Mesh::RowsX3f::Zero(rig.rig.vertexCount(), 3);
  for (int k = 0; k < rig.regionCount(); ++k)
    sum += engine::regionShapeDelta(rig, k, shape);
  EXPECT_LT((sum - rig.rig.shapes[shape].delta).cwiseAbs().maxCoeff(), 1e-5f);
  // a one-sided region leaves the other side of the face still
  const engine::Mesh::RowsX3f left_upper = engine::regionShapeDelta(rig, 0, shape);
  EXPECT_LT(left_upper.cwiseAbs().sum(), rig.rig.shapes[shape].delta.cwiseAbs().sum());

  engine::RegionRig global;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::global, global).ok());
  EXPECT_EQ(global.region_names, (std::vector<std::string>{"global"}));
  EXPECT_EQ(engine::regionShapeDelta(global, 0, shape), global.rig.shapes[shape].delta);
}

TEST(RegionRig, NamesTheMissingMaskFile) {
  SampleProject s;
  const auto missing = s.project.masks[1].path;
  std::filesystem::remove(missing);
  engine::RegionRig rig;
  const engine::Status status = engine::loadRegionRig(s.project, engine::SolveMode::localized, rig);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.text().find(missing.filename().string()), std::string::npos) << status.text();
}

} // namespace
