// Region influence in the studio, headless (MockRenderer): the live solve leaves out of each region the shapes its
// mask barely covers (as `retarget` does), follows region edits (an added region gets its own influence instead of
// breaking the solve), and the Regions panel lists the brush region's shapes with their influence.
#include <gtest/gtest.h>

#include <imgui_internal.h>

#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui-influence"));

void frames(studio::Studio& app, int n) {
  for (int i = 0; i < n; ++i)
    app.frameTick(1.0 / 60.0);
}

void settle(studio::Studio& app) {
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 2);
}

// The bundled sample, open in a headless studio with its take solved.
class StudioInfluence : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_TRUE(app.openProject(test_support::writeSample(config.dir))) << app.error();
    settle(app);
  }
  ScopedConfig config;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app{renderer, test_support::quietStudioOptions()};
};

int index(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

TEST_F(StudioInfluence, TheLiveSolveLeavesOutTheShapesARegionBarelyCovers) {
  const studio::Document& doc = *app.document();
  const int frown = doc.rig.shapeIndex("mouthFrown"), brow = doc.rig.shapeIndex("browRaise");
  const int upper = index(doc.masks.region_names, "left_upper");
  ASSERT_GE(frown, 0);
  ASSERT_GE(upper, 0);
  ASSERT_EQ(doc.solved_shapes.rows(), doc.rig.shapeCount());
  EXPECT_FALSE(doc.solved_shapes(frown, upper));
  EXPECT_TRUE(doc.solved_shapes(brow, upper));
  ASSERT_TRUE(app.solve() && app.solve()->status.ok()) << (app.solve() ? app.solve()->status.text() : "no solve");
  const int n = app.solve()->shape_count;
  EXPECT_EQ(app.solve()->weights.row(upper * n + frown).cwiseAbs().maxCoeff(), 0.0f);
  EXPECT_GT(app.solve()->weights.row(upper * n + brow).maxCoeff(), 0.1f);
  ASSERT_TRUE(app.solve()->setup);
  EXPECT_EQ(app.solve()->setup->solved, doc.solved_shapes);
}

// Adding a region changes the mask set: its influence is recomputed and the solve runs with five regions (before
// region influence followed the masks, the stale four-region table made the solve fail).
TEST_F(StudioInfluence, AnAddedRegionGetsItsOwnInfluenceAndTheSolveRuns) {
  ASSERT_TRUE(app.addRegion("extra"));
  settle(app);
  const studio::Document& doc = *app.document();
  EXPECT_EQ(doc.influence.rows(), 5);
  EXPECT_EQ(doc.solved_shapes.cols(), 5);
  // an empty region covers no deformation: it solves nothing
  EXPECT_EQ(doc.influence.row(4).maxCoeff(), 0.0);
  ASSERT_TRUE(app.solve());
  EXPECT_TRUE(app.solve()->status.ok()) << app.solve()->status.text();
  EXPECT_EQ(app.solve()->region_count, 5);
}

TEST_F(StudioInfluence, TheRegionsPanelRowsGreyTheShapesARegionDoesNotSolve) {
  const studio::Document& doc = *app.document();
  const int upper = index(doc.masks.region_names, "left_upper");
  const auto rows = studio::regionShapeRows(doc, upper);
  ASSERT_EQ(static_cast<int>(rows.size()), doc.rig.shapeCount());
  int greyed = 0;
  for (const auto& row : rows) {
    greyed += row.solved ? 0 : 1;
    if (row.name == "mouthFrown") {
      EXPECT_FALSE(row.solved);
    }
    if (row.name == "browRaise") {
      EXPECT_TRUE(row.solved);
    }
    EXPECT_EQ(row.solved, row.influence >= doc.project.min_influence) << row.name;
  }
  EXPECT_GT(greyed, 3);
  // the panel draws them without trouble with the Regions section open
  ImGuiWindow* tools = ImGui::FindWindowByName("Tools");
  ASSERT_NE(tools, nullptr);
  tools->StateStorage.SetInt(tools->GetID("Regions"), 1);
  frames(app, 2);
  EXPECT_TRUE(studio::regionShapeRows(doc, 99).empty());
}

} // namespace
