// The studio's basis tools, headless (MockRenderer, popups off): projects with shapes that have no pose yet, poses
// from the rig, "Suggest from take" on a synthetic range-of-motion take whose holds are known, the basis diagnostics
// and the head-marker fit strip on the timeline.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/solve/retarget.h"
#include "engine/solve/retarget_warnings.h"
#include "engine/suggest/take_basis_suggestion.h"
#include "render/mock_renderer.h"
#include "sample_rom.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;
namespace fs = std::filesystem;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui-basis"));

studio::StudioOptions testOptions() {
  studio::StudioOptions options;
  options.popups = false;
  options.autosave_seconds = 0.0;
  return options;
}

void frames(studio::Studio& app, int n, double seconds = 1.0 / 60.0) {
  for (int i = 0; i < n; ++i)
    app.frameTick(seconds);
}

// Lets the running solve land (and draws the frames after it).
void settle(studio::Studio& app) {
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 2);
}

void openSidebarHeader(const char* label) {
  ImGuiWindow* window = ImGui::FindWindowByName("Tools");
  ASSERT_NE(window, nullptr);
  window->StateStorage.SetInt(window->GetID(label), 1);
}

int shapeIndex(const studio::Document& doc, const std::string& name) {
  for (size_t i = 0; i < doc.project.rig.shapes.size(); ++i)
    if (doc.project.rig.shapes[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "the rig has no shape " << name;
  return 0;
}

// The sample project with basis.shapes edited by `edit`, written beside it as `name`.
fs::path editedSample(const ScopedConfig& config, const std::string& name,
                      const std::function<void(nlohmann::json&)>& edit) {
  const fs::path sample = test_support::writeSample(config.dir);
  nlohmann::json json = nlohmann::json::parse(test_support::readText(sample));
  edit(json);
  const fs::path project = sample.parent_path() / name;
  std::ofstream(project) << json.dump(2);
  return project;
}

bool sameCurve(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (size_t f = 0; f < a.size(); ++f)
    if (std::isnan(a[f]) != std::isnan(b[f]) || (!std::isnan(a[f]) && std::abs(a[f] - b[f]) > 1e-5f)) return false;
  return true;
}

// [SECTION] Shapes without a pose

TEST(StudioBasis, ProjectWithoutBasisShapesLoadsReadsTheTakeAndWaitsForEveryPose) {
  ScopedConfig config;
  const fs::path project =
      editedSample(config, "no_shapes.json", [](nlohmann::json& json) { json["basis"].erase("shapes"); });
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  EXPECT_EQ(doc.project.shapesWithoutPose().size(), doc.project.rig.shapes.size());
  ASSERT_TRUE(app.solve().has_value());
  EXPECT_FALSE(app.hasSolve()) << "no solve until every shape has a pose";
  EXPECT_EQ(app.solve()->shapes_without_pose.size(), doc.project.rig.shapes.size());
  EXPECT_NE(app.solve()->status.text().find("no solve until every shape has a basis pose"), std::string::npos)
      << app.solve()->status.text();
  EXPECT_EQ(app.error(), "") << "missing poses are a notice in the panel, not an error";
  EXPECT_GT(app.clock().frameCount(), 0) << "the timeline still plays the take, to pick the poses' frames";
  EXPECT_FALSE(app.headFit().empty()) << "the head fit needs the neutral only";
  EXPECT_FALSE(app.basisDiagnosticsReady());
  // The Basis panel opened by itself, with its notice and every row marked "no pose"; the timeline's "not solved".
  ImGuiWindow* tools = ImGui::FindWindowByName("Tools");
  ASSERT_NE(tools, nullptr);
  EXPECT_EQ(tools->StateStorage.GetInt(tools->GetID("Basis"), 0), 1) << "the Basis panel is open";
  frames(app, 3);
  for (int pose = 0; pose < doc.rig.shapeCount(); ++pose) {
    EXPECT_TRUE(app.basisPose(pose).take.empty());
    EXPECT_FALSE(app.basisPose(pose).from_rig);
  }
}

TEST(StudioBasis, IncompleteBasisSolvesOnceTheLastPoseIsGiven) {
  ScopedConfig config;
  const fs::path project =
      editedSample(config, "incomplete.json", [](nlohmann::json& json) { json["basis"]["shapes"].erase("blink"); });
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  EXPECT_EQ(doc.project.shapesWithoutPose(), std::vector<std::string>{"blink"});
  EXPECT_FALSE(app.hasSolve());
  ASSERT_EQ(app.solve()->shapes_without_pose, std::vector<std::string>{"blink"});
  openSidebarHeader("Basis");
  app.selectBasisPose(shapeIndex(doc, "blink"));
  frames(app, 2); // the editor of a pose without one
  // The pose the sample generator gave it: training frame 10.
  ASSERT_TRUE(app.setBasisPose(shapeIndex(doc, "blink"), {doc.project.basis_neutral.take, 10, 10})) << app.error();
  settle(app);
  EXPECT_TRUE(app.hasSolve()) << app.solve()->status.text();
  EXPECT_TRUE(app.basisDiagnosticsReady());
  // Undo takes the pose away again: back to "not solved".
  ASSERT_TRUE(doc.undo.undo());
  settle(app);
  EXPECT_FALSE(app.hasSolve());
  EXPECT_FALSE(app.basisDiagnosticsReady());
}

// [SECTION] Poses from the rig

TEST(StudioBasis, FromRigIsOneUndoStepShowsAsRigAndSavesAsRig) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  const int blink = shapeIndex(doc, "blink");
  const engine::BasisFrames captured = app.basisPose(blink);
  ASSERT_FALSE(captured.from_rig);
  const Eigen::MatrixXf weights_before = app.solve()->weights;

  openSidebarHeader("Basis");
  app.selectBasisPose(blink);
  ASSERT_TRUE(app.usePoseFromRig(blink)) << app.error();
  EXPECT_TRUE(app.basisPose(blink).from_rig);
  EXPECT_EQ(doc.undo.undoLabel(), "blink from rig");
  EXPECT_TRUE(app.usePoseFromRig(blink)) << "already from the rig: nothing to do";
  EXPECT_EQ(doc.undo.undoCount(), 1) << "one step, not two";
  EXPECT_FALSE(app.usePoseFromRig(studio::Studio::kNeutralPose)) << "the neutral must be captured";
  settle(app); // the Basis panel draws the rig row and the editor of a rig pose
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();
  EXPECT_GT((app.solve()->weights - weights_before).cwiseAbs().maxCoeff(), 1e-4f) << "the rig pose is in the basis";

  ASSERT_TRUE(app.save()) << app.error();
  const nlohmann::json saved = nlohmann::json::parse(test_support::readText(project));
  EXPECT_EQ(saved["basis"]["shapes"]["blink"], "rig");

  ASSERT_TRUE(doc.undo.undo());
  EXPECT_EQ(app.basisPose(blink), captured);
  settle(app);
  ASSERT_TRUE(app.hasSolve());
  EXPECT_LT((app.solve()->weights - weights_before).cwiseAbs().maxCoeff(), 1e-5f);
}

// [SECTION] Suggest from take

// The sample rig with a synthetic range-of-motion take as its second take and as the basis neutral's take, and no
// basis poses at all: what a new user with a range-of-motion session starts from.
struct RomProject {
  test_support::SampleRom rom;
  std::vector<test_support::Hold> holds;
  fs::path file;

  RomProject() {
    holds = rom.writeRom("rom.trc", 11.5, 0.1, 11);
    rom.project.basis_neutral = {rom.dir / "rom.trc", 0, 0};
    rom.project.basis_shapes.clear();
    rom.project.takes = {rom.project.takes.at(0), rom.dir / "rom.trc"};
    file = rom.dir / "rom_project.json";
    EXPECT_TRUE(engine::writeProject(file, rom.project).ok());
  }
};

TEST(StudioBasis, SuggestFromTakeListsTheEnginesHoldsJumpsToThemAndAcceptsUndoably) {
  ScopedConfig config;
  RomProject rom;
  HeadlessImGui imgui(1280.0f, 800.0f);
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(rom.file)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  ASSERT_FALSE(app.hasSolve());
  openSidebarHeader("Basis");
  frames(app, 1);

  // On the timeline's take (the performance) first, then on the range-of-motion take.
  app.selectTake(1);
  settle(app);
  ASSERT_EQ(app.takeIndex(), 1);
  ASSERT_TRUE(app.suggestBasis(false)) << app.error();
  EXPECT_FALSE(app.suggestBasis(false)) << "one search at a time";
  frames(app, 2); // the progress bar while it runs (the UI thread does not wait)
  ASSERT_TRUE(app.waitForSuggestion(test_support::kJobWaitSeconds));
  frames(app, 3); // the "Suggested basis" window
  ASSERT_TRUE(app.basisSuggestion().has_value()) << app.suggestionError();
  const engine::TakeBasisSuggestion& suggestion = *app.basisSuggestion();
  ASSERT_NE(ImGui::FindWindowByName("Suggested basis"), nullptr);
  EXPECT_TRUE(ImGui::FindWindowByName("Suggested basis")->WasActive);

  // The same as the engine's (what `mocapblend suggest-basis` prints), and every shape inside its hold.
  engine::TakeCache cache;
  engine::TakeBasisSuggestion expected;
  ASSERT_TRUE(engine::suggestBasisFromTakes(doc.project, doc.rig, {doc.project.takes[1]}, {}, cache, expected).ok());
  ASSERT_EQ(suggestion.shapes.size(), expected.shapes.size());
  ASSERT_EQ(suggestion.shapes.size(), static_cast<size_t>(doc.rig.shapeCount()));
  for (size_t row = 0; row < suggestion.shapes.size(); ++row) {
    const engine::ShapeSuggestion& shape = suggestion.shapes[row];
    EXPECT_EQ(suggestion.shape_names[row], expected.shape_names[row]);
    EXPECT_EQ(shape.best.first, expected.shapes[row].best.first);
    EXPECT_EQ(shape.best.last, expected.shapes[row].best.last);
    EXPECT_DOUBLE_EQ(shape.best.score, expected.shapes[row].best.score);
    EXPECT_EQ(shape.runner_ups.size(), expected.shapes[row].runner_ups.size());
    EXPECT_GE(shape.best.first, rom.holds[shape.shape].first) << suggestion.shape_names[row];
    EXPECT_LE(shape.best.last, rom.holds[shape.shape].last) << suggestion.shape_names[row];
    EXPECT_TRUE(shape.confident) << suggestion.shape_names[row];
  }

  // A row's jump from the other take switches the timeline to the range-of-motion take at the hold's first frame.
  app.selectTake(0);
  settle(app);
  ASSERT_EQ(app.takeIndex(), 0);
  ASSERT_TRUE(app.jumpToSuggestion(2));
  settle(app);
  EXPECT_EQ(app.takeIndex(), 1);
  EXPECT_EQ(app.clock().frame(), suggestion.shapes[2].best.first);
  // ... and on the same take it seeks at once (to a runner-up here, when there is one).
  if (!suggestion.shapes[3].runner_ups.empty()) {
    ASSERT_TRUE(app.jumpToSuggestion(3, 0));
    EXPECT_EQ(app.clock().frame(), suggestion.shapes[3].runner_ups[0].first);
  }
  EXPECT_FALSE(app.jumpToSuggestion(999));

  // Accept one row: one undo step named after the shape; undo un-accepts it.
  const std::string first_name = suggestion.shape_names[0];
  ASSERT_TRUE(app.acceptSuggestion(0)) << app.error();
  EXPECT_TRUE(app.suggestionAccepted(0));
  EXPECT_EQ(doc.undo.undoLabel(), "Accept suggested " + first_name);
  EXPECT_EQ(doc.project.basis_shapes.at(first_name), engine::suggestedPose(suggestion, suggestion.shapes[0].best));
  EXPECT_EQ(doc.project.basis_shapes.at(first_name).take, doc.project.takes[1]);
  frames(app, 2);
  ASSERT_TRUE(doc.undo.undo());
  EXPECT_FALSE(app.suggestionAccepted(0));
  EXPECT_EQ(doc.project.basis_shapes.count(first_name), 0u);
  ASSERT_TRUE(doc.undo.redo());
  EXPECT_TRUE(app.suggestionAccepted(0));

  // Reject one, accept all confident: the rest in one step, the rejected one left out.
  app.rejectSuggestion(1);
  EXPECT_TRUE(app.suggestionRejected(1));
  const int steps = doc.undo.undoCount();
  const int accepted = app.acceptConfidentSuggestions();
  EXPECT_EQ(accepted, static_cast<int>(suggestion.shapes.size()) - 2);
  EXPECT_EQ(doc.undo.undoCount(), steps + 1) << "accept-all is one undo step";
  EXPECT_EQ(doc.undo.undoLabel(), "Accept " + std::to_string(accepted) + " suggested poses");
  EXPECT_FALSE(app.suggestionAccepted(1));
  EXPECT_EQ(doc.project.shapesWithoutPose(), std::vector<std::string>{suggestion.shape_names[1]});
  EXPECT_EQ(app.acceptConfidentSuggestions(), 0) << "nothing left to accept";
  frames(app, 2);
  ASSERT_TRUE(doc.undo.undo());
  EXPECT_EQ(doc.project.shapesWithoutPose().size(), suggestion.shapes.size() - 1);
  ASSERT_TRUE(doc.undo.redo());

  // The rejected one accepted after all: the basis is complete and the take solves.
  ASSERT_TRUE(app.acceptSuggestion(1));
  EXPECT_TRUE(doc.project.shapesWithoutPose().empty());
  settle(app);
  EXPECT_TRUE(app.hasSolve()) << app.solve()->status.text();
  EXPECT_TRUE(app.basisDiagnosticsReady());
}

TEST(StudioBasis, SuggestFromTakeWithoutMarkerUvsShowsTheEnginesError) {
  ScopedConfig config;
  const fs::path project = editedSample(config, "unplaced.json",
                                        [](nlohmann::json& json) { json["markers"]["uv"] = nlohmann::json::object(); });
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  openSidebarHeader("Basis");
  ASSERT_TRUE(app.suggestBasis(true));
  ASSERT_TRUE(app.waitForSuggestion(test_support::kJobWaitSeconds));
  frames(app, 2);
  EXPECT_FALSE(app.basisSuggestion().has_value());
  EXPECT_NE(app.suggestionError().find("UV"), std::string::npos) << app.suggestionError();
}

// [SECTION] Diagnostics

TEST(StudioBasis, DiagnosticsNameShapesSharingFramesAndFollowBasisEdits) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  ASSERT_TRUE(app.basisDiagnosticsReady());
  // What `mocapblend info` reports for the same project.
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  ASSERT_TRUE(engine::prepareRetarget(doc.project, {}, cache, setup).ok());
  EXPECT_EQ(app.basisWarnings(), engine::setupWarnings(doc.project, setup));
  EXPECT_EQ(app.markerLayoutReport(), engine::observationReport(engine::setupDiagnostics(doc.project, setup),
                                                                setup.shape_names, setup.region_names));
  const size_t warnings_before = app.basisWarnings().size();

  // Two shapes given the same frame: named in a warning once the re-solve lands.
  const int blink = shapeIndex(doc, "blink");
  const int other = blink == 0 ? 1 : 0;
  ASSERT_TRUE(app.setBasisPose(other, app.basisPose(blink))) << app.error();
  settle(app);
  openSidebarHeader("Basis");
  frames(app, 2);
  ASSERT_TRUE(app.basisDiagnosticsReady());
  bool named = false;
  for (const std::string& w : app.basisWarnings())
    named = named || (w.find("\"blink\"") != std::string::npos &&
                      w.find("\"" + doc.project.rig.shapes[other].name + "\"") != std::string::npos &&
                      w.find("same frames") != std::string::npos);
  EXPECT_TRUE(named) << "no same-frames warning for blink and " << doc.project.rig.shapes[other].name;
  ASSERT_TRUE(doc.undo.undo());
  settle(app);
  EXPECT_EQ(app.basisWarnings().size(), warnings_before);
}

bool mentions(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& line) { return line.find(text) != line.npos; });
}

TEST(StudioBasis, MarkerLayoutReportFollowsTheMasksAsPainted) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  ASSERT_TRUE(app.basisDiagnosticsReady());
  EXPECT_FALSE(mentions(app.markerLayoutReport(), "\"extra\""));
  // A new, empty region weights no marker: it observes no shape, and the report (of the live masks) says so.
  ASSERT_TRUE(app.addRegion("extra"));
  settle(app);
  ASSERT_TRUE(app.basisDiagnosticsReady());
  EXPECT_TRUE(mentions(app.markerLayoutReport(), "region \"extra\" (0 weighted markers) barely observes"))
      << (app.markerLayoutReport().empty() ? "(empty report)" : app.markerLayoutReport().back());
  openSidebarHeader("Basis");
  frames(app, 2);
  ASSERT_TRUE(app.document()->undo.undo());
  settle(app);
  EXPECT_FALSE(mentions(app.markerLayoutReport(), "\"extra\""));
}

// [SECTION] Head fit

// The timeline strip's screen rectangle: the last 18 pixels of the Timeline window's content.
ImRect headFitStrip() {
  ImGuiWindow* window = ImGui::FindWindowByName("Timeline");
  EXPECT_NE(window, nullptr);
  const ImRect content = window->ContentRegionRect;
  const float bottom = window->Pos.y + window->Size.y - window->WindowPadding.y;
  return ImRect(ImVec2(content.Min.x, bottom - 18.0f), ImVec2(content.Max.x, bottom));
}

TEST(StudioBasis, HeadFitStripShowsTakeHeadFitWithATooltipAndFollowsTheNeutral) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  settle(app);
  studio::Document& doc = *app.document();
  ASSERT_TRUE(app.hasSolve());
  // engine::takeHeadFit under the solve's stabilizer, frame by frame.
  auto expectedCurve = [&] {
    engine::TakeCache cache;
    engine::Status status;
    const engine::Take* take = cache.get(doc.project.takes[app.takeIndex()], status);
    EXPECT_NE(take, nullptr) << status.text();
    std::vector<float> rms;
    EXPECT_TRUE(engine::takeHeadFit(*app.solve()->setup, *take, "take", rms).ok());
    return rms;
  };
  const std::vector<float> before = expectedCurve();
  ASSERT_EQ(static_cast<int>(app.headFit().size()), app.clock().frameCount());
  EXPECT_TRUE(sameCurve(app.headFit(), before));
  EXPECT_DOUBLE_EQ(app.headFitStats().median_mm, engine::headFitStats(before).median_mm);
  EXPECT_DOUBLE_EQ(app.headFitStats().threshold_mm, engine::kHeadFitThresholdMm);

  // Hovering the strip shows the tooltip; pressing in it scrubs like the bar above.
  const ImRect strip = headFitStrip();
  HeadlessImGui::mouse(strip.Min.x + 0.25f * strip.GetWidth(), strip.GetCenter().y, false);
  frames(app, 2);
  ImGuiWindow* tooltip = ImGui::FindWindowByName("##Tooltip_00");
  ASSERT_NE(tooltip, nullptr) << "no tooltip over the head-fit strip";
  EXPECT_TRUE(tooltip->WasActive);
  HeadlessImGui::mouse(strip.Min.x + 0.25f * strip.GetWidth(), strip.GetCenter().y, true);
  frames(app, 2);
  HeadlessImGui::mouse(strip.Min.x + 0.25f * strip.GetWidth(), strip.GetCenter().y, false);
  frames(app, 1);
  EXPECT_NEAR(app.clock().frame(), 0.25 * (app.clock().frameCount() - 1), 0.02 * app.clock().frameCount());

  // Another basis neutral (another head reference): the curve is recomputed with the re-solve.
  engine::BasisFrames neutral = app.basisPose(studio::Studio::kNeutralPose);
  neutral.first = neutral.last = 3;
  ASSERT_TRUE(app.setBasisPose(studio::Studio::kNeutralPose, neutral)) << app.error();
  settle(app);
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();
  const std::vector<float> after = expectedCurve();
  EXPECT_FALSE(sameCurve(before, after)) << "the neutral's head markers are the reference";
  EXPECT_TRUE(sameCurve(app.headFit(), after));
}

} // namespace
