// The studio's panels as free functions over their contexts, without a Studio: each draws from what its context
// hands it, edits only its own UI state, and asks for everything else through StudioActions (here a recorder).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <imgui_internal.h> // the items' ids, to find where to click
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "document.h"
#include "file_browser.h"
#include "panels/basis_panel.h"
#include "panels/brush_panel.h"
#include "panels/display_panel.h"
#include "panels/help_panel.h"
#include "panels/markers_panel.h"
#include "panels/menu_bar_panel.h"
#include "panels/project_dialogs.h"
#include "panels/project_panel.h"
#include "panels/regions_panel.h"
#include "panels/timeline_panel.h"
#include "recent_projects.h"
#include "studio_test_support.h"
#include "take_preview.h"

namespace {

using test_support::HeadlessImGui;

// StudioActions that only count the calls (and the last arguments).
struct RecordedActions final : studio::StudioActions {
  std::map<std::string, int> calls;
  int last_region = -2, last_take = -2;

  void requestOpen(const std::filesystem::path&) override { ++calls["requestOpen"]; }
  void showOpenDialog() override { ++calls["showOpenDialog"]; }
  bool save() override { return ++calls["save"] > 0; }
  bool saveAs(const std::filesystem::path&) override { return ++calls["saveAs"] > 0; }
  void showSaveAsDialog() override { ++calls["showSaveAsDialog"]; }
  void showExportDialog() override { ++calls["showExportDialog"]; }
  bool exportTake(const std::filesystem::path&) override { return ++calls["exportTake"] > 0; }
  void removeMissingRecent() override { ++calls["removeMissingRecent"]; }
  void requestQuit() override { ++calls["requestQuit"]; }
  std::string guardQuestion() const override { return "?"; }
  void resolveGuard(studio::GuardChoice) override { ++calls["resolveGuard"]; }
  bool recoverMasks() override { return ++calls["recoverMasks"] > 0; }
  void discardRecovery() override { ++calls["discardRecovery"]; }
  void undo() override { ++calls["undo"]; }
  void redo() override { ++calls["redo"]; }
  void fitUvView() override { ++calls["fitUvView"]; }
  void selectTake(int index) override {
    ++calls["selectTake"];
    last_take = index;
  }
  bool addRegion(const std::string&) override { return ++calls["addRegion"] > 0; }
  bool removeRegion(int region) override {
    last_region = region;
    return ++calls["removeRegion"] > 0;
  }
  bool renameRegion(int, const std::string&) override { return ++calls["renameRegion"] > 0; }
  void showSuggestRegions() override { ++calls["showSuggestRegions"]; }
  engine::BasisFrames basisPose(int) const override { return {}; }
  void selectBasisPose(int) override { ++calls["selectBasisPose"]; }
  bool setBasisPose(int, const engine::BasisFrames&, const std::string&) override {
    return ++calls["setBasisPose"] > 0;
  }
  bool useCurrentFrame(int) override { return ++calls["useCurrentFrame"] > 0; }
  bool usePoseFromRig(int) override { return ++calls["usePoseFromRig"] > 0; }
  bool suggestBasis(bool) override { return ++calls["suggestBasis"] > 0; }
  bool suggestionAccepted(int) const override { return false; }
  bool suggestionRejected(int) const override { return false; }
  bool acceptSuggestion(int) override { return ++calls["acceptSuggestion"] > 0; }
  void rejectSuggestion(int) override { ++calls["rejectSuggestion"]; }
  int acceptConfidentSuggestions() override { return ++calls["acceptConfidentSuggestions"]; }
  bool jumpToSuggestion(int, int) override { return ++calls["jumpToSuggestion"] > 0; }
  bool placeMarkers() override { return ++calls["placeMarkers"] > 0; }
};

// One frame with the mouse at `mouse`: `draw` submits the panel (in a window it opens, or one of the panel's own).
template <class Draw>
void frame(const ImVec2& mouse, bool left, Draw&& draw) {
  HeadlessImGui::mouse(mouse.x, mouse.y, left);
  ImGui::NewFrame();
  draw();
  ImGui::Render();
}

// `draw` inside a fixed window "Panel" at the top left, as the sidebar places its sections.
template <class Draw>
auto inPanel(Draw&& draw) {
  return [draw] {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(320, 560));
    ImGui::Begin("Panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
    draw();
    ImGui::End();
  };
}

// Where the item `id` of window `window_name` is: the first point, scanning the window, where ImGui hovers it.
template <class Draw>
std::optional<ImVec2> findItem(const char* window_name, ImGuiID id, Draw&& draw) {
  frame(ImVec2(-100, -100), false, draw);
  const ImGuiWindow* window = ImGui::FindWindowByName(window_name);
  if (window == nullptr) return std::nullopt;
  for (float y = window->Pos.y + 2.0f; y < window->Pos.y + window->Size.y; y += 4.0f)
    for (float x = window->Pos.x + 2.0f; x < window->Pos.x + window->Size.x; x += 8.0f) {
      frame(ImVec2(x, y), false, draw);
      if (GImGui->HoveredId == id) return ImVec2(x, y);
    }
  return std::nullopt;
}

// Clicks the item `id`: press and release over it. @return false if it was not found
template <class Draw>
bool click(const char* window_name, ImGuiID id, Draw&& draw) {
  const std::optional<ImVec2> at = findItem(window_name, id, draw);
  if (!at) return false;
  frame(*at, true, draw);
  frame(*at, false, draw);
  return true;
}

ImGuiID itemId(const char* window_name, const char* label) {
  ImGuiWindow* window = ImGui::FindWindowByName(window_name);
  return window ? window->GetID(label) : 0;
}

// The id of `label` under ImGui::PushID(index) in the window.
ImGuiID itemId(const char* window_name, int index, const char* label) {
  ImGuiWindow* window = ImGui::FindWindowByName(window_name);
  return window ? ImHashStr(label, 0, ImHashData(&index, sizeof index, window->ID)) : 0;
}

struct PanelFixture {
  test_support::TempDir dir;
  std::unique_ptr<studio::Document> doc;
  RecordedActions actions;
  PanelFixture() {
    const engine::Status status = engine::openProjectSession(test_support::writeSample(dir), doc);
    EXPECT_TRUE(status.ok()) << status.text();
  }
};

TEST(StudioPanels, EveryPanelDrawsFromItsContextAloneAndAsksForNothingUntouched) {
  PanelFixture f;
  ASSERT_NE(f.doc, nullptr);
  HeadlessImGui imgui;
  const studio::Document& doc = *f.doc;
  studio::DisplaySettings display;
  bool help = true, guard_popup = false, recovery_popup = false, all_takes = false, window = false;
  studio::RecentProjects recent(f.dir / "recent.json");
  engine::Brush brush;
  bool mirror = false;
  std::vector<glm::vec3> colours(static_cast<size_t>(doc.regionCount()), glm::vec3(0.5f));
  std::vector<bool> visible(static_cast<size_t>(doc.regionCount()), true);
  int solo = -1, selected = 0, rename_region = -1, selected_pose = -1, first = 0, last = 0;
  std::uint64_t looks = 0;
  char rename[64] = {};
  bool typing = false;
  studio::TakePreview takes;
  studio::FileBrowser browser;
  studio::PlaybackClock clock;
  clock.setTake(30.0, 120);
  const std::optional<studio::SolveResult> no_solve;
  const std::vector<std::string> none;
  const std::vector<float> no_fit;
  const engine::HeadFitStats stats;
  const std::string empty, take = doc.project.takes.empty() ? "" : doc.project.takes.front().string();
  const std::filesystem::path take_path = take;
  auto draw = [&] {
    studio::MenuBarPanelContext menu{.document = &doc,
                                     .stroke_open = false,
                                     .recent = recent,
                                     .can_export = false,
                                     .display = display,
                                     .show_help = help,
                                     .ui_scale = 1.0f,
                                     .actions = f.actions};
    studio::drawMenuBarPanel(menu);
    inPanel([&] {
      studio::ProjectPanelContext project{.document = doc, .actions = f.actions};
      studio::drawProjectPanel(project);
      studio::RegionsPanelContext regions{.document = doc,
                                          .ui = {colours, visible, solo, looks, selected, rename_region, rename,
                                                 static_cast<int>(sizeof rename), typing},
                                          .actions = f.actions};
      studio::drawRegionsPanel(regions);
      studio::BasisPanelContext basis{
          .document = doc,
          .timeline_take = take_path,
          .clock = clock,
          .takes = takes,
          .ui = {selected_pose, first, last, empty, all_takes, window},
          .suggestion_error = empty,
          .diagnostics = {.warnings = none, .layout_report = none, .head_fit_summary = empty},
          .actions = f.actions};
      studio::drawBasisPanel(basis);
      studio::MarkersPanelContext markers{.document = doc, .placement_summary = empty, .actions = f.actions};
      studio::drawMarkersPanel(markers);
      studio::BrushPanelContext brush_panel{.brush = brush, .mirror = mirror, .undo = &doc.undo};
      studio::drawBrushPanel(brush_panel);
      studio::DisplayPanelContext display_panel{.display = display};
      studio::drawDisplayPanel(display_panel);
    })();
    studio::TimelinePanelContext timeline{.rect = {{320, 400}, {960, 600}},
                                          .document = &doc,
                                          .take = take_path,
                                          .clock = clock,
                                          .solve = no_solve,
                                          .export_message = empty,
                                          .head_fit = {no_fit, stats, empty},
                                          .actions = f.actions};
    studio::drawTimelinePanel(timeline);
    studio::HelpPanelContext help_panel{.open = help};
    studio::drawHelpPanel(help_panel);
    studio::ProjectDialogsContext dialogs{.browser = browser,
                                          .guard_popup = guard_popup,
                                          .recovery_popup = recovery_popup,
                                          .recovery_file = take_path,
                                          .actions = f.actions};
    studio::drawProjectDialogs(dialogs);
  };
  for (int i = 0; i < 4; ++i)
    frame(ImVec2(-100, -100), false, draw);
  EXPECT_TRUE(f.actions.calls.empty()) << f.actions.calls.begin()->first;
  EXPECT_NE(ImGui::FindWindowByName("Timeline"), nullptr);
  EXPECT_NE(ImGui::FindWindowByName("Shortcuts (F1)"), nullptr);
  // The rename field took the selected region's name; the colours were not touched.
  EXPECT_EQ(std::string(rename), doc.masks.region_names[0]);
  EXPECT_EQ(looks, 0u);
}

TEST(StudioPanels, RegionsPanelAsksTheStudioForEditsAndEditsItsLooks) {
  PanelFixture f;
  ASSERT_NE(f.doc, nullptr);
  ASSERT_GE(f.doc->regionCount(), 3);
  HeadlessImGui imgui;
  std::vector<glm::vec3> colours(static_cast<size_t>(f.doc->regionCount()), glm::vec3(0.5f));
  std::vector<bool> visible(static_cast<size_t>(f.doc->regionCount()), true);
  int solo = -1, selected = 0, rename_region = -1;
  std::uint64_t looks = 0;
  char rename[64] = {};
  bool typing = false;
  auto draw = inPanel([&] {
    studio::RegionsPanelContext context{
        .document = *f.doc,
        .ui = {colours, visible, solo, looks, selected, rename_region, rename, static_cast<int>(sizeof rename), typing},
        .actions = f.actions};
    studio::drawRegionsPanel(context);
  });
  frame(ImVec2(-100, -100), false, draw);
  ASSERT_TRUE(click("Panel", itemId("Panel", "+ Add"), draw));
  EXPECT_EQ(f.actions.calls["addRegion"], 1);
  ASSERT_TRUE(click("Panel", itemId("Panel", 1, "S"), draw));
  EXPECT_EQ(solo, 1);
  EXPECT_EQ(looks, 1u) << "the renderer's styles follow the looks' revision";
  const std::string name = f.doc->masks.region_names[2];
  ASSERT_TRUE(click("Panel", itemId("Panel", 2, name.c_str()), draw));
  EXPECT_EQ(selected, 2);
  frame(ImVec2(-100, -100), false, draw);
  EXPECT_EQ(std::string(rename), name) << "the rename field follows the selection";
  ASSERT_TRUE(click("Panel", itemId("Panel", "- Remove"), draw));
  EXPECT_EQ(f.actions.calls["removeRegion"], 1);
  EXPECT_EQ(f.actions.last_region, 2);
  ASSERT_TRUE(click("Panel", itemId("Panel", "Suggest regions..."), draw));
  EXPECT_EQ(f.actions.calls["showSuggestRegions"], 1);
  EXPECT_EQ(f.actions.calls.size(), 3u);
}

TEST(StudioPanels, BrushPanelEditsTheBrushAndTheMirror) {
  HeadlessImGui imgui;
  engine::Brush brush;
  bool mirror = false;
  auto draw = inPanel([&] {
    studio::BrushPanelContext context{.brush = brush, .mirror = mirror};
    studio::drawBrushPanel(context);
  });
  frame(ImVec2(-100, -100), false, draw);
  ASSERT_TRUE(click("Panel", itemId("Panel", "Erase"), draw));
  EXPECT_EQ(brush.mode, engine::BrushMode::kErase);
  ASSERT_TRUE(click("Panel", itemId("Panel", "Mirror (X)"), draw));
  EXPECT_TRUE(mirror);
}

TEST(StudioPanels, TimelineScrubsTheClockAndPicksATakeThroughTheActions) {
  PanelFixture f;
  ASSERT_NE(f.doc, nullptr);
  HeadlessImGui imgui;
  studio::PlaybackClock clock;
  clock.setTake(30.0, 301);
  const std::optional<studio::SolveResult> no_solve;
  const std::vector<float> no_fit;
  const engine::HeadFitStats stats;
  const std::string empty;
  const std::filesystem::path take = studio::timelineTakes(f.doc->project).front();
  auto draw = [&] {
    studio::TimelinePanelContext context{.rect = {{0, 300}, {900, 560}},
                                         .document = f.doc.get(),
                                         .take = take,
                                         .clock = clock,
                                         .solve = no_solve,
                                         .export_message = empty,
                                         .head_fit = {no_fit, stats, empty},
                                         .actions = f.actions};
    studio::drawTimelinePanel(context);
  };
  frame(ImVec2(-100, -100), false, draw);
  ASSERT_TRUE(click("Timeline", itemId("Timeline", "Play"), draw));
  EXPECT_TRUE(clock.playing());
  ASSERT_TRUE(click("Timeline", itemId("Timeline", "Pause"), draw));
  EXPECT_FALSE(clock.playing());
  ASSERT_TRUE(click("Timeline", itemId("Timeline", ">"), draw));
  EXPECT_EQ(clock.frame(), 1);
  // The scrub bar: a press in it seeks to the frame under the mouse.
  const std::optional<ImVec2> scrub = findItem("Timeline", itemId("Timeline", "##scrub"), draw);
  ASSERT_TRUE(scrub.has_value());
  frame(ImVec2(450.0f, scrub->y), true, draw);
  frame(ImVec2(450.0f, scrub->y), false, draw);
  EXPECT_NEAR(clock.frame(), 150, 10);
  EXPECT_TRUE(f.actions.calls.empty()) << "the transport is the clock's, not the studio's";
}

TEST(StudioPanels, NoPanelOrToolSeesTheStudio) {
  // The panels and tools get what they need through their contexts and arguments, never the Studio class.
  int files = 0;
  for (const char* folder : {"app/studio/panels", "app/studio/tools"})
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(MOCAPBLEND_SOURCE_DIR) / folder)) {
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);)
        EXPECT_EQ(line.find("#include \"studio.h\""), std::string::npos) << entry.path() << ": " << line;
      ++files;
    }
  EXPECT_GE(files, 10);
}

} // namespace
