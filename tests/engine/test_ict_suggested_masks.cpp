// Suggested masks on the real ICT-FaceKit rig: the paper's Figure 2 (ict_one_sided_project.h: symmetric shapes merged
// from the L/R pairs, a performance posed by the split shapes) solved with suggested masks for K = 4 and K = 6 is at
// least as accurate as with the hand-made left/right split, against the ground truth at every paintable vertex.
#include <gtest/gtest.h>

#include "engine/project/project.h"
#include "ict_one_sided_errors.h"
#include "ict_one_sided_project.h"
#include "shared_data.h"
#include "suggested_masks_project.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

TEST(IctSuggestedMasks, Figure2IsAtLeastAsAccurateAsTheHandMadeSplit) {
  const fs::path ict = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(ict / "generic_neutral_mesh.obj");
  test_support::TempDir dir;
  test_support::IctOneSidedProject fixture;
  ASSERT_EQ(test_support::writeIctOneSidedProject(dir / "project", ict, fixture), "");
  engine::Project project;
  ASSERT_TRUE(engine::readProject(fixture.project_file, project).ok());
  const int frames = static_cast<int>(fixture.performance_weights.cols());

  test_support::FaceErrors hand;
  ASSERT_EQ(test_support::faceErrors(project, engine::SolveMode::localized, fixture, hand), "");
  for (const int K : {4, 6}) {
    SCOPED_TRACE("K = " + std::to_string(K));
    engine::Project suggested; // at the hand split's resolution
    ASSERT_EQ(test_support::withSuggestedMasks(project, fixture.rig, K, 256, dir / ("suggested-" + std::to_string(K)),
                                               suggested),
              "");
    test_support::FaceErrors errors;
    ASSERT_EQ(test_support::faceErrors(suggested, engine::SolveMode::localized, fixture, errors), "");
    // over the whole take; and over each pose's held frames (after the smoothed solve's first three) no worse
    // than 0.01 mm (measured: the left wink's error is 0.022 mm with either set, the others are lower with these)
    EXPECT_LE(errors.mean(0, frames - 1), hand.mean(0, frames - 1));
    for (const int first : {0, 20, 40})
      EXPECT_LE(errors.mean(first + 3, first + 19), hand.mean(first + 3, first + 19) + 0.01) << "frames " << first;
  }
}

} // namespace
