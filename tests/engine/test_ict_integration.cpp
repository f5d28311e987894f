// Integration on the real ICT-FaceKit rig: a project with markers at face vertices, symmetric shapes merged from the
// upstream L/R pairs, left/right masks; a synthetic one-sided take is retargeted through the whole pipeline.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/project/project.h"
#include "engine/solve/retarget.h"
#include "ict_one_sided_project.h"
#include "shared_data.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

TEST(IctIntegration, LocalizedRecoversOneSidedExpressionsOnTheRealRig) {
  const fs::path ict = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(ict / "generic_neutral_mesh.obj");
  test_support::TempDir dir;
  test_support::IctOneSidedProject fixture;
  ASSERT_EQ(test_support::writeIctOneSidedProject(dir.path(), ict, fixture), "");
  const engine::Rig& rig = fixture.rig;
  const int n = rig.shapeCount(), frames = static_cast<int>(fixture.performance_weights.cols());

  engine::Project project;
  ASSERT_TRUE(engine::readProject(fixture.project_file, project).ok());
  auto solve = [&](engine::SolveMode mode) {
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    engine::RetargetOverrides overrides;
    overrides.mode = mode;
    const auto status = engine::prepareRetarget(project, overrides, cache, setup);
    EXPECT_TRUE(status.ok()) << status.text();
    engine::Status take_status;
    const engine::Take* take = cache.get(project.takes[0], take_status);
    EXPECT_NE(take, nullptr);
    Eigen::MatrixXd W(setup.shapeCount() * setup.regionCount(), frames);
    EXPECT_TRUE(engine::retargetTake(setup, *take, "performance", [&](int first, const Eigen::MatrixXd& chunk) {
                  W.middleCols(first, chunk.cols()) = chunk;
                  return std::string();
                }).ok());
    return W;
  };
  const int blink = rig.shapeIndex("eyeBlink"), smile = rig.shapeIndex("mouthSmile");
  const Eigen::MatrixXd L = solve(engine::SolveMode::localized);
  // regions: left (rows 0..n-1), right (rows n..2n-1)
  EXPECT_NEAR(L(blink, 10), 0.9, 0.08);
  EXPECT_LT(L(n + blink, 10), 0.08);
  EXPECT_NEAR(L(n + smile, 30), 0.7, 0.1);
  EXPECT_LT(L(smile, 30), 0.12);
  // one weight per shape for the whole face cannot be 0.9 on one side and 0 on the other
  const Eigen::MatrixXd G = solve(engine::SolveMode::global);
  EXPECT_GT(std::abs(G(blink, 10) - 0.9), 0.25);
}

} // namespace
