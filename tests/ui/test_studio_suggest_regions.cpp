// "Suggest regions..." in the studio, headless (MockRenderer): the suggestion runs in the background and wakes the
// UI when it lands; its preview replaces the masks in the views only (the document, its names, masks and undo stack
// stay as they are); Accept replaces the masks and region names as one undo step named after K, Undo gives the
// previous ones back bit for bit, Cancel changes nothing; the take is re-solved on the accepted regions.
#include <gtest/gtest.h>

#include <atomic>
#include <imgui_internal.h>
#include <string>
#include <vector>

#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"
#include "ui_wake.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui-suggest-regions"));

void frames(studio::Studio& app, int n) {
  for (int i = 0; i < n; ++i)
    app.frameTick(1.0 / 60.0);
}

void settle(studio::Studio& app) {
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(120.0));
  frames(app, 2);
}

// What the document holds that a suggestion could change.
struct DocumentState {
  std::vector<std::string> names;
  int width = 0, height = 0, regions = 0;
  std::vector<float> masks;
  int undo_steps = 0;
  std::uint64_t undo_revision = 0;
  bool modified = false;

  explicit DocumentState(const studio::Document& doc)
      : names(doc.masks.region_names), width(doc.masks.width()), height(doc.masks.height()), regions(doc.regionCount()),
        masks(doc.masks.image.data), undo_steps(doc.undo.undoCount()), undo_revision(doc.undo.revision()),
        modified(doc.undo.isModified()) {}
  bool operator==(const DocumentState&) const = default;
};

std::ostream& operator<<(std::ostream& out, const DocumentState& s) {
  out << s.regions << " regions (";
  for (const std::string& name : s.names)
    out << name << " ";
  return out << "), " << s.width << "x" << s.height << ", " << s.undo_steps << " undo steps, revision "
             << s.undo_revision << (s.modified ? ", modified" : "");
}

// The bundled sample, open in a headless studio with its take solved.
class StudioSuggestRegions : public ::testing::Test {
protected:
  void SetUp() override {
    ASSERT_TRUE(app.openProject(test_support::writeSample(config.dir))) << app.error();
    settle(app);
  }
  // Computes a suggestion of `regions` regions as the window's Compute does, and lets it land.
  void suggest(int regions) {
    app.showSuggestRegions();
    ASSERT_TRUE(app.suggestRegions(regions, engine::SideSplit::automatic, engine::MaskSuggestionOptions{}.feather))
        << app.regionSuggestionError();
    ASSERT_TRUE(app.waitForRegionSuggestion(120.0));
    frames(app, 2);
    ASSERT_NE(app.regionSuggestion(), nullptr) << app.regionSuggestionError();
  }
  ScopedConfig config;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app{renderer, test_support::quietStudioOptions()};
};

TEST_F(StudioSuggestRegions, ThePreviewShowsTheSuggestionWithoutChangingTheDocument) {
  const DocumentState before(*app.document());
  ASSERT_EQ(before.regions, 4);
  suggest(6);
  const studio::MaskSuggestionResult& shown = *app.regionSuggestion();
  ASSERT_EQ(shown.suggestion.regions.size(), 6u);
  EXPECT_EQ(shown.suggestion.masks.width, before.width); // the document's resolution
  EXPECT_EQ(shown.suggestion.masks.height, before.height);
  EXPECT_EQ(shown.reports.size(), 6u);
  for (const engine::RegionReport& report : shown.reports)
    EXPECT_TRUE(report.markers_placed) << report.region; // the sample's markers have UVs
  EXPECT_EQ(shown.marker_weights.rows(), static_cast<Eigen::Index>(app.document()->project.face_markers.size()));
  // the views show the suggested masks in the palette's colours...
  EXPECT_EQ(renderer.mask_regions, 6);
  ASSERT_EQ(renderer.last_styles.size(), 6u);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(renderer.last_styles[k].colour, studio::regionPaletteColour(k));
  // ...the window lists them...
  const ImGuiWindow* window = ImGui::FindWindowByName("Suggest regions");
  ASSERT_NE(window, nullptr);
  EXPECT_TRUE(window->WasActive);
  // ...and the document is untouched, however long the preview stays
  frames(app, 5);
  EXPECT_EQ(DocumentState(*app.document()), before);
  EXPECT_EQ(app.document()->vertex_weights.cols(), 4);
}

TEST_F(StudioSuggestRegions, AcceptReplacesMasksAndNamesAsOneUndoStepNamedAfterK) {
  const DocumentState before(*app.document());
  suggest(6);
  std::vector<std::string> names;
  for (const engine::SuggestedRegion& region : app.regionSuggestion()->suggestion.regions)
    names.push_back(region.name);
  const std::vector<float> masks = app.regionSuggestion()->suggestion.masks.data;
  ASSERT_TRUE(app.acceptRegionSuggestion());
  frames(app, 2);
  const studio::Document& doc = *app.document();
  EXPECT_EQ(doc.regionCount(), 6);
  EXPECT_EQ(doc.masks.region_names, names);
  EXPECT_TRUE(doc.masks.image.data == masks);
  EXPECT_EQ(doc.undo.undoCount(), before.undo_steps + 1);
  EXPECT_EQ(doc.undo.undoLabel(), "Suggest 6 regions");
  EXPECT_TRUE(doc.undo.isModified());
  // the preview is over: the window closed, the views show the document's (now suggested) masks
  EXPECT_EQ(app.regionSuggestion(), nullptr);
  EXPECT_FALSE(app.suggestRegionsWindowOpen());
  EXPECT_EQ(renderer.mask_regions, 6);
  EXPECT_EQ(renderer.last_styles.size(), 6u);
  EXPECT_FALSE(app.acceptRegionSuggestion()); // nothing left to accept
}

TEST_F(StudioSuggestRegions, UndoRestoresThePreviousMasksAndNamesExactly) {
  const DocumentState before(*app.document());
  suggest(5);
  ASSERT_TRUE(app.acceptRegionSuggestion());
  frames(app, 2);
  const DocumentState accepted(*app.document());
  ASSERT_EQ(accepted.regions, 5);
  app.document()->undo.undo();
  frames(app, 2);
  const DocumentState undone(*app.document());
  EXPECT_EQ(undone.names, before.names);
  EXPECT_EQ(undone.regions, before.regions);
  EXPECT_TRUE(undone.masks == before.masks) << "the masks differ after undo";
  EXPECT_EQ(undone.undo_steps, before.undo_steps);
  EXPECT_FALSE(undone.modified);
  EXPECT_EQ(renderer.mask_regions, 4);
  app.document()->undo.redo();
  frames(app, 2);
  EXPECT_EQ(DocumentState(*app.document()).names, accepted.names);
  EXPECT_TRUE(DocumentState(*app.document()).masks == accepted.masks) << "the masks differ after redo";
}

TEST_F(StudioSuggestRegions, CancelLeavesEverythingUnchanged) {
  const DocumentState before(*app.document());
  const int mask_uploads = renderer.mask_calls;
  suggest(3);
  EXPECT_EQ(renderer.mask_regions, 3);
  app.cancelRegionSuggestion();
  frames(app, 2);
  EXPECT_EQ(DocumentState(*app.document()), before);
  EXPECT_EQ(app.regionSuggestion(), nullptr);
  EXPECT_FALSE(app.suggestRegionsWindowOpen());
  // the views are back on the document's masks, re-uploaded whole, in the regions' own colours
  EXPECT_GT(renderer.mask_calls, mask_uploads + 1);
  EXPECT_EQ(renderer.mask_regions, 4);
  EXPECT_EQ(renderer.last_styles.size(), 4u);
  EXPECT_FALSE(app.acceptRegionSuggestion());
  EXPECT_EQ(DocumentState(*app.document()), before);
}

TEST_F(StudioSuggestRegions, ACancelledSuggestionThatLandsLaterIsDropped) {
  const DocumentState before(*app.document());
  app.showSuggestRegions();
  ASSERT_TRUE(app.suggestRegions(4, engine::SideSplit::split, 0.05));
  app.cancelRegionSuggestion(); // while it runs
  ASSERT_TRUE(app.waitForRegionSuggestion(120.0));
  frames(app, 2);
  EXPECT_EQ(app.regionSuggestion(), nullptr);
  EXPECT_EQ(renderer.mask_regions, 4);
  EXPECT_EQ(DocumentState(*app.document()), before);
}

TEST_F(StudioSuggestRegions, TheTakeIsReSolvedOnTheAcceptedRegions) {
  suggest(6);
  const std::uint64_t solves = app.solvesStarted();
  ASSERT_TRUE(app.acceptRegionSuggestion());
  frames(app, 1);
  EXPECT_GT(app.solvesStarted(), solves); // as after any region edit
  settle(app);
  const studio::Document& doc = *app.document();
  // region influence follows the new masks...
  EXPECT_EQ(doc.vertex_weights.cols(), 6);
  EXPECT_EQ(doc.marker_weights.cols(), 6);
  EXPECT_EQ(doc.influence.rows(), 6);
  EXPECT_EQ(doc.solved_shapes.cols(), 6);
  // ...and the solve ran on them
  ASSERT_TRUE(app.solve());
  ASSERT_TRUE(app.solve()->status.ok()) << app.solve()->status.text();
  EXPECT_EQ(app.solve()->region_count, 6);
  EXPECT_EQ(app.frameWeights().rows(), 6);
  EXPECT_GT(app.frameWeights().maxCoeff(), 0.0f);
}

// A drag across the UV view at the layout's interior marker (a paintable spot).
void dragInUvView(studio::Studio& app) {
  const studio::Document& doc = *app.document();
  const int q = test_support::interiorMarker(doc);
  ASSERT_GE(q, 0);
  const glm::vec2 start = app.uvToScreen(glm::vec2(doc.marker_uv(q, 0), doc.marker_uv(q, 1)) + glm::vec2(0.02f, 0.0f));
  for (int i = 0; i < 6; ++i) {
    HeadlessImGui::mouse(start.x + 3.0f * i, start.y, true);
    frames(app, 1);
  }
  HeadlessImGui::mouse(start.x, start.y, false);
  frames(app, 2);
}

TEST_F(StudioSuggestRegions, PaintingWaitsWhileThePreviewIsShown) {
  suggest(4);
  const DocumentState before(*app.document());
  dragInUvView(app);
  EXPECT_EQ(DocumentState(*app.document()), before); // no stroke painted the masks the views do not show
  app.cancelRegionSuggestion();
  frames(app, 2);
  dragInUvView(app);
  EXPECT_EQ(app.document()->undo.undoCount(), before.undo_steps + 1); // the same drag paints without the preview
}

std::atomic<int> g_wakes{0};

TEST_F(StudioSuggestRegions, TheFinishedSuggestionWakesTheEventDrivenLoop) {
  frames(app, 5);
  ASSERT_EQ(app.idleSeconds(), studio::Studio::kIdleForever); // idle: the loop would sleep
  studio::setUiWakeHandler([] { ++g_wakes; });
  const int wakes = g_wakes.load();
  app.showSuggestRegions();
  ASSERT_TRUE(app.suggestRegions(6, engine::SideSplit::automatic, 0.08));
  EXPECT_TRUE(app.suggestingRegions());
  EXPECT_LE(app.idleSeconds(), 0.25); // the progress bar moves while it runs
  ASSERT_TRUE(app.waitForRegionSuggestion(120.0));
  studio::setUiWakeHandler(nullptr);
  EXPECT_GT(g_wakes.load(), wakes); // its end wakes the loop
  frames(app, 1);                   // one frame (the one the wake gives) picks the result up
  EXPECT_NE(app.regionSuggestion(), nullptr);
}

TEST_F(StudioSuggestRegions, ABadRegionCountIsReportedInTheWindow) {
  app.showSuggestRegions();
  ASSERT_TRUE(app.suggestRegions(engine::kMaxSuggestedRegions + 1, engine::SideSplit::automatic, 0.08));
  ASSERT_TRUE(app.waitForRegionSuggestion(120.0));
  frames(app, 2);
  EXPECT_EQ(app.regionSuggestion(), nullptr);
  EXPECT_NE(app.regionSuggestionError().find("could not suggest regions"), std::string::npos)
      << app.regionSuggestionError();
  EXPECT_EQ(app.document()->regionCount(), 4);
}

TEST(StudioSuggestRegionsLabel, NamesTheUndoStepAfterK) {
  EXPECT_EQ(studio::suggestRegionsLabel(1), "Suggest 1 region");
  EXPECT_EQ(studio::suggestRegionsLabel(4), "Suggest 4 regions");
}

} // namespace
