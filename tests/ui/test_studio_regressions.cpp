// Regression tests for the studio bugs found by hand (issue 12): each drives the studio headless (mock renderer,
// synthetic ImGui input) the way the bug was met, and checks what the user sees.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <imgui_internal.h> // the Timeline window's extent (bug 9) and the export dialog's title (bug 4)
#include <iterator>

#include "engine/solve/marker_residuals.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;
namespace fs = std::filesystem;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui-regressions"));

struct App {
  ScopedConfig config;
  HeadlessImGui imgui{960.0f, 600.0f};
  render::MockRenderer renderer;
  studio::Studio app{renderer, test_support::quietStudioOptions()};
  fs::path project;
  void open(bool wait = true) {
    project = test_support::writeSample(config.dir);
    ASSERT_TRUE(app.openProject(project)) << app.error();
    if (wait) {
      ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
    }
    frames(3);
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i)
      app.frameTick(1.0 / 60.0);
  }
  void tap(int key) {
    HeadlessImGui::key(key, true);
    frames(1);
    HeadlessImGui::key(key, false);
    frames(1);
  }
  // A left-button drag in the UV view through `uvs` (pressed on the first, released after the last).
  void drag(const std::vector<glm::vec2>& uvs) {
    for (const glm::vec2& uv : uvs) {
      const glm::vec2 p = app.uvToScreen(uv);
      HeadlessImGui::mouse(p.x, p.y, true);
      frames(1);
    }
    HeadlessImGui::mouse(10.0f, 10.0f, false);
    frames(2);
  }
  studio::Document& doc() { return *app.document(); }
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Bug 1: "+ Add" then "- Remove": painting failed with "brush region 4 is outside [0, 4)" and the rename field
// kept the removed name.
TEST(StudioRegressions, RemovingTheAddedRegionLeavesAPaintableBrushAndTheRenameFieldOnIt) {
  App a;
  a.open(false);
  ASSERT_TRUE(a.app.addRegion("extra"));
  a.frames(2);
  EXPECT_EQ(a.app.brush().region, 4);
  EXPECT_EQ(a.app.renameFieldText(), "extra");
  ASSERT_TRUE(a.app.removeRegion(a.app.brush().region));
  a.frames(2);
  ASSERT_EQ(a.doc().regionCount(), 4);
  EXPECT_LT(a.app.brush().region, 4);
  EXPECT_EQ(a.app.renameFieldText(), a.doc().masks.region_names[a.app.brush().region]);
  const std::vector<float> before = a.doc().masks.image.data;
  a.drag({{0.7f, 0.7f}, {0.72f, 0.7f}, {0.74f, 0.7f}}); // outside the brush region's own quadrant
  EXPECT_EQ(a.app.error(), "");
  EXPECT_NE(a.doc().masks.image.data, before) << "the stroke painted";
  // The field renames the region it shows.
  ASSERT_TRUE(a.app.renameRegion(a.app.brush().region, "jaw"));
  a.frames(1);
  EXPECT_EQ(a.app.renameFieldText(), "jaw");
  // Undo of the rename shows the old name again.
  ASSERT_TRUE(a.doc().undo.undo());
  a.frames(1);
  EXPECT_EQ(a.app.renameFieldText(), a.doc().masks.region_names[a.app.brush().region]);
}

// Bug 3: with residual heat on, side by side coloured the global pane's markers with the localized residuals.
TEST(StudioRegressions, SideBySideHeatColoursTheGlobalPaneByTheGlobalSolvesFit) {
  App a;
  a.open();
  a.app.display().side_by_side = true;
  a.app.display().residual_heat = true;
  a.frames(1);
  ASSERT_TRUE(a.app.waitForCompareSolve(test_support::kJobWaitSeconds));
  a.app.clock().seek(200);
  a.frames(3);
  ASSERT_TRUE(a.app.hasCompareSolve());
  const Eigen::VectorXf& global = a.app.compareMarkerResiduals();
  const Eigen::VectorXf& local = a.app.markerResiduals();
  const studio::Document& doc = *a.app.document();
  ASSERT_EQ(global.size(), static_cast<Eigen::Index>(doc.project.face_markers.size()));
  ASSERT_EQ(local.size(), global.size());
  // Independently: the global solve's frame 200 against its own targets.
  const studio::SolveResult& solve = *a.app.solve();
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  ASSERT_TRUE(solve.targets->frame(200, t, present));
  ASSERT_EQ(a.app.compareFrameWeights().rows(), doc.regionCount());
  const Eigen::MatrixXd Wg = a.app.compareFrameWeights().row(0).transpose().cast<double>();
  const Eigen::VectorXf expected =
      engine::markerResiduals(solve.setup->S, Wg, Eigen::MatrixXd::Ones(global.size(), 1), t, present.data());
  int differ = 0;
  for (Eigen::Index q = 0; q < global.size(); ++q) {
    if (std::isnan(expected[q])) continue;
    EXPECT_NEAR(global[q], expected[q], 1e-3f) << q;
    differ += std::abs(global[q] - local[q]) > 0.05f;
  }
  EXPECT_GT(differ, 0) << "a one-sided frame fits differently globally and locally";
  // The renderer's left-pane colours are the global heat, so they differ from the right pane's somewhere.
  int coloured = 0;
  for (const render::MarkerDot& dot : a.renderer.last_markers)
    coloured += glm::length(dot.compare_colour - dot.colour) > 0.02f;
  EXPECT_GT(coloured, 0);
  // Without side by side, both are the same colour.
  a.app.display().side_by_side = false;
  a.frames(2);
  for (const render::MarkerDot& dot : a.renderer.last_markers)
    EXPECT_EQ(dot.compare_colour, dot.colour);
}

// Bug 4: File > Export... showed a dialog titled "Save project as" that listed only folders and .json files.
TEST(StudioRegressions, ExportDialogIsTitledExportAndListsExportedFiles) {
  App a;
  a.open();
  const fs::path folder = a.project.parent_path();
  for (const char* name : {"take.glb", "take.anim", "take.csv", "notes.txt"})
    std::ofstream(folder / name) << "x";
  a.app.showExportDialog();
  a.frames(2);
  studio::FileBrowser& browser = a.app.fileBrowser();
  ASSERT_TRUE(browser.visible());
  EXPECT_EQ(browser.mode(), studio::FileBrowser::Mode::kExport);
  std::vector<std::string> files;
  for (const studio::FileEntry& entry : browser.entries())
    if (!entry.folder) files.push_back(entry.name);
  for (const char* name : {"take.glb", "take.anim", "take.csv", "project.json"})
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
  EXPECT_EQ(std::find(files.begin(), files.end(), "notes.txt"), files.end());
  const ImGuiWindow* window = ImGui::FindWindowByName("Export take###file_browser");
  ASSERT_NE(window, nullptr) << "the dialog is titled Export take";
  EXPECT_TRUE(window->WasActive);
  // A name without an extension exports a glTF binary.
  browser.setTypedPath("out");
  const std::optional<fs::path> chosen = browser.submit();
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(chosen->filename(), "out.glb");
  // Save As is still the project dialog.
  a.app.showSaveAsDialog();
  EXPECT_EQ(browser.mode(), studio::FileBrowser::Mode::kSave);
  EXPECT_STREQ(studio::FileBrowser::title(studio::FileBrowser::Mode::kSave), "Save project as");
}

// Bug 5: a failed Open closed the open project; the guard's text named two "project.json" ambiguously.
TEST(StudioRegressions, FailedOpenKeepsTheOpenProjectAndTheGuardNamesBothByPath) {
  App a;
  a.open(false);
  const fs::path bad = a.config.dir.write("broken/project.json", "{ not json");
  EXPECT_FALSE(a.app.openProject(bad));
  EXPECT_NE(a.app.error().find(bad.string()), std::string::npos) << a.app.error();
  ASSERT_NE(a.app.document(), nullptr) << "the open project stays open";
  EXPECT_EQ(a.app.document()->project.file, a.project);
  a.frames(2);
  ASSERT_NE(a.app.document(), nullptr);

  engine::SampleProjectSummary other;
  ASSERT_TRUE(engine::writeSampleProject(a.config.dir / "other", &other).ok());
  ASSERT_TRUE(a.app.addRegion()); // unsaved changes
  a.app.requestOpen(other.project);
  a.frames(1);
  ASSERT_EQ(a.app.pendingGuard(), studio::GuardAction::kOpen);
  const std::string question = a.app.guardQuestion();
  EXPECT_NE(question.find(a.project.string()), std::string::npos) << question;
  EXPECT_NE(question.find(fs::path(other.project).string()), std::string::npos) << question;
  a.app.resolveGuard(studio::GuardChoice::kCancel);
  EXPECT_EQ(a.app.guardQuestion(), "");
}

// Bug 7: the Basis editor's frame fields kept the frame of an undone "Use current frame".
TEST(StudioRegressions, BasisFrameFieldsFollowTheUndoOfUseCurrentFrame) {
  App a;
  a.open();
  const int pose = 1;
  const engine::BasisFrames original = a.app.basisPose(pose);
  a.app.selectBasisPose(pose);
  a.frames(1);
  EXPECT_EQ(a.app.basisEditFrames(), std::make_pair(original.first, original.last));
  a.app.clock().seek(120);
  ASSERT_TRUE(a.app.useCurrentFrame(pose)) << a.app.error();
  a.frames(1);
  EXPECT_EQ(a.app.basisEditFrames(), std::make_pair(120, 120));
  ASSERT_TRUE(a.doc().undo.undo());
  a.frames(1);
  EXPECT_EQ(a.app.basisPose(pose), original);
  EXPECT_EQ(a.app.basisEditFrames(), std::make_pair(original.first, original.last));
  ASSERT_TRUE(a.doc().undo.redo());
  a.frames(1);
  EXPECT_EQ(a.app.basisEditFrames(), std::make_pair(120, 120));
}

// Bug 8: Esc cancelled the stroke, but with the button still held the next frame started a new one and painted.
TEST(StudioRegressions, EscCancelsTheStrokeAndTheHeldButtonPaintsNothingUntilReleased) {
  App a;
  a.open(false);
  const std::vector<float> before = a.doc().masks.image.data;
  a.app.brush().strength = 1.0f;
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 p = a.app.uvToScreen({0.3f + 0.02f * i, 0.3f});
    HeadlessImGui::mouse(p.x, p.y, true);
    a.frames(1);
  }
  ASSERT_NE(a.doc().masks.image.data, before) << "the stroke paints while open";
  HeadlessImGui::key(GLFW_KEY_ESCAPE, true);
  a.frames(1);
  HeadlessImGui::key(GLFW_KEY_ESCAPE, false);
  EXPECT_EQ(a.doc().masks.image.data, before) << "Esc rolled the stroke back";
  for (int i = 0; i < 4; ++i) {
    const glm::vec2 p = a.app.uvToScreen({0.4f + 0.02f * i, 0.3f});
    HeadlessImGui::mouse(p.x, p.y, true); // still held, still moving
    a.frames(1);
  }
  HeadlessImGui::mouse(10.0f, 10.0f, false);
  a.frames(2);
  EXPECT_EQ(a.doc().masks.image.data, before) << "no dab after the cancel";
  EXPECT_EQ(a.doc().undo.undoCount(), 0);
  // The next press paints again.
  a.drag({{0.3f, 0.3f}, {0.32f, 0.3f}});
  EXPECT_NE(a.doc().masks.image.data, before);
  EXPECT_EQ(a.doc().undo.undoCount(), 1);
}

// Bug 9: the timeline's status text ("solved N frames in X s, fit Y mm") ran past the panel's right edge.
TEST(StudioRegressions, TimelineStatusStaysInsideThePanel) {
  App a;
  a.open();
  ASSERT_TRUE(a.app.hasSolve());
  a.frames(2);
  const ImGuiWindow* timeline = ImGui::FindWindowByName("Timeline");
  ASSERT_NE(timeline, nullptr);
  EXPECT_LE(timeline->DC.CursorMaxPos.x, timeline->WorkRect.Max.x + 0.5f)
      << "an item of the timeline ends at x = " << timeline->DC.CursorMaxPos.x << ", past the panel's right edge at "
      << timeline->WorkRect.Max.x;
}

// Friction: a stroke that started within 7 px of a marker moved the marker.
TEST(StudioRegressions, StrokeFromAMarkerPaintsUnlessTheMarkerToolOrShiftIsOn) {
  App a;
  a.open(false);
  studio::Document& doc = a.doc();
  const int q = test_support::interiorMarker(doc);
  ASSERT_GE(q, 0);
  const std::string name = doc.project.face_markers[q];
  const Eigen::Vector2d start = doc.project.marker_uv.at(name);
  const glm::vec2 uv(static_cast<float>(start.x()), static_cast<float>(start.y()));
  EXPECT_FALSE(a.app.display().drag_markers) << "the marker tool is off by default";
  const std::vector<float> before = doc.masks.image.data;
  a.drag({uv, uv + glm::vec2(0.01f, 0.0f), uv + glm::vec2(0.02f, 0.0f)});
  EXPECT_EQ(doc.project.marker_uv.at(name), start) << "the marker stays";
  EXPECT_NE(doc.masks.image.data, before) << "the stroke painted";
  ASSERT_TRUE(doc.undo.undo());
  a.frames(1);
  // Shift+drag moves it.
  ImGui::GetIO().KeyShift = true;
  a.drag({uv, uv + glm::vec2(0.01f, 0.0f), uv + glm::vec2(0.02f, 0.0f)});
  ImGui::GetIO().KeyShift = false;
  EXPECT_NEAR(doc.project.marker_uv.at(name).x(), start.x() + 0.02, 3e-3) << "the marker followed the drag";
  EXPECT_EQ(doc.masks.image.data, before) << "moving a marker does not paint";
  ASSERT_TRUE(doc.undo.undo());
  a.frames(1);
  // So does the marker tool.
  a.app.display().drag_markers = true;
  a.drag({uv, uv + glm::vec2(0.01f, 0.0f)});
  EXPECT_NEAR(doc.project.marker_uv.at(name).x(), start.x() + 0.01, 2e-3) << "the marker followed the drag";
  EXPECT_EQ(doc.masks.image.data, before);
}

// Friction: one missing or corrupt mask PNG refused the whole project.
TEST(StudioRegressions, MissingOrCorruptMaskOpensTheRegionEmptyWithAWarningAndSavingKeepsTheFile) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  const fs::path masks = project.parent_path() / "masks";
  fs::remove(masks / "left_upper.png");
  std::ofstream(masks / "right_lower.png", std::ios::binary | std::ios::trunc) << "not a PNG";
  HeadlessImGui imgui(960.0f, 600.0f);
  render::MockRenderer renderer;
  studio::Studio app(renderer, test_support::quietStudioOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  studio::Document& doc = *app.document();
  ASSERT_EQ(app.warnings().size(), 2u);
  EXPECT_NE(app.warnings()[0].find("left_upper.png"), std::string::npos) << app.warnings()[0];
  EXPECT_NE(app.warnings()[1].find("right_lower.png"), std::string::npos) << app.warnings()[1];
  EXPECT_NE(app.warnings()[0].find("opens empty"), std::string::npos) << app.warnings()[0];
  ASSERT_EQ(doc.regionCount(), 4);
  // The readable regions share every texel: the unreadable ones are empty wherever another region has paint.
  const int x = doc.masks.image.texelX(0.25f), y = doc.masks.image.texelY(0.75f); // right_upper (region 1)
  EXPECT_LT(doc.masks.image.at(0, x, y), 1e-6f);
  EXPECT_LT(doc.masks.image.at(3, x, y), 1e-6f);
  // The take still solves (with the masks as they are).
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  for (int i = 0; i < 3; ++i)
    app.frameTick(1.0 / 60.0);
  EXPECT_TRUE(app.hasSolve()) << (app.solve() ? app.solve()->status.text() : "no solve");

  // Saving after painting another region writes that region but leaves the unreadable files alone.
  const auto stroke = [&](int region, float u) {
    app.brush().region = region;
    app.brush().strength = 1.0f;
    for (const float du : {0.0f, 0.02f}) {
      const glm::vec2 p = app.uvToScreen({u + du, 0.6f});
      HeadlessImGui::mouse(p.x, p.y, true);
      app.frameTick(1.0 / 60.0);
    }
    HeadlessImGui::mouse(10.0f, 10.0f, false);
    app.frameTick(1.0 / 60.0);
  };
  stroke(1, 0.6f);
  ASSERT_TRUE(app.save()) << app.error();
  EXPECT_FALSE(fs::exists(masks / "left_upper.png")) << "the missing file stays missing";
  EXPECT_EQ(readFile(masks / "right_lower.png"), "not a PNG") << "the corrupt file is not overwritten";
  // Painting the missing region makes it the user's: the next save writes it.
  stroke(0, 0.3f);
  ASSERT_TRUE(app.save()) << app.error();
  EXPECT_TRUE(fs::exists(masks / "left_upper.png"));
  EXPECT_EQ(readFile(masks / "right_lower.png"), "not a PNG");
  // A project whose masks are all unreadable still does not open (there is no size to paint at).
  for (const char* name : {"left_upper.png", "right_upper.png", "left_lower.png"})
    fs::remove(masks / name);
  studio::Studio second(renderer, test_support::quietStudioOptions());
  EXPECT_FALSE(second.openProject(project));
  EXPECT_NE(second.error().find("left_upper.png"), std::string::npos) << second.error();
}

// Friction: brush, mirror and playback speed were not remembered across launches.
TEST(StudioRegressions, BrushMirrorAndSpeedAreRememberedAcrossLaunches) {
  ScopedConfig config;
  HeadlessImGui imgui(960.0f, 600.0f);
  render::MockRenderer renderer;
  {
    studio::StudioOptions options = test_support::quietStudioOptions();
    studio::Studio first(renderer, options);
    EXPECT_EQ(first.settings(), studio::StudioSettings{}) << "a first launch has the defaults";
    first.brush().radius = 0.07f;
    first.brush().strength = 0.3f;
    first.brush().hardness = 0.9f;
    first.brush().mode = engine::BrushMode::kErase;
    first.setMirror(true);
    first.clock().speed = 0.5;
    first.clock().loop = false;
    first.frameTick(1.0 / 60.0);
  }
  EXPECT_TRUE(fs::exists(config.config() / "studio.json"));
  studio::Studio second(renderer, test_support::quietStudioOptions());
  EXPECT_FLOAT_EQ(second.brush().radius, 0.07f);
  EXPECT_FLOAT_EQ(second.brush().strength, 0.3f);
  EXPECT_FLOAT_EQ(second.brush().hardness, 0.9f);
  EXPECT_EQ(second.brush().mode, engine::BrushMode::kErase);
  EXPECT_TRUE(second.mirror());
  EXPECT_DOUBLE_EQ(second.clock().speed, 0.5);
  EXPECT_FALSE(second.clock().loop);
  // Opening a project keeps the playback settings.
  ASSERT_TRUE(second.openProject(test_support::writeSample(config.dir))) << second.error();
  EXPECT_DOUBLE_EQ(second.clock().speed, 0.5);
  // A scripted run (--screenshot) neither reads nor writes them.
  studio::StudioOptions scripted = test_support::quietStudioOptions();
  scripted.keep_user_state = false;
  studio::Studio third(renderer, scripted);
  EXPECT_EQ(third.settings(), studio::StudioSettings{});
  // A damaged file is reported and ignored.
  std::ofstream(config.config() / "studio.json", std::ios::trunc) << "{ nope";
  studio::Studio fourth(renderer, test_support::quietStudioOptions());
  EXPECT_EQ(fourth.settings(), studio::StudioSettings{});
  EXPECT_NE(fourth.error().find("studio.json"), std::string::npos) << fourth.error();
}

// Friction: the README's "pick the training take in the timeline, scrub to the frame" could not be done: the
// sample's timeline listed only the performance.
TEST(StudioRegressions, TimelineListsTheTrainingTakeSoAPoseCanBePickedFromIt) {
  App a;
  a.open();
  const std::vector<fs::path> takes = studio::timelineTakes(a.doc().project);
  const size_t performances = a.doc().project.takes.size();
  ASSERT_EQ(takes.size(), performances + 1);
  for (size_t t = 0; t < performances; ++t)
    EXPECT_EQ(takes[t], a.doc().project.takes[t]);
  EXPECT_EQ(takes.back().filename(), "training.c3d");
  a.app.selectTake(static_cast<int>(performances));
  ASSERT_TRUE(a.app.waitForSolve(test_support::kJobWaitSeconds));
  a.frames(2);
  EXPECT_EQ(a.app.timelineTake(), takes.back());
  ASSERT_TRUE(a.app.hasSolve()) << a.app.solve()->status.text();
  ASSERT_GT(a.app.clock().frameCount(), 12);
  a.app.clock().seek(12);
  ASSERT_TRUE(a.app.useCurrentFrame(2)) << a.app.error();
  EXPECT_EQ(a.app.basisPose(2).take, takes.back());
  EXPECT_EQ(a.app.basisPose(2).first, 12);
  // The project's own take list is unchanged (the training take is not saved as a performance).
  EXPECT_EQ(a.doc().project.takes.size(), performances);
}

} // namespace
