// Studio project handling, headless (MockRenderer, injected clock, popups off - the tests answer the dialogs through
// the API the dialog buttons call): basis edits and "Use current frame", Save As round trip, the unsaved-changes
// guard, recent projects persistence, mask autosave + recovery, the file browser and Place markers.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>
#include <thread>
#include <unistd.h>

#include "engine/config_directory.h"
#include "engine/mask/mask_recovery.h"
#include "engine/recent_projects.h"
#include "engine/solve/retarget.h"
#include "engine/suggest/marker_placement.h"
#include "render/mock_renderer.h"
#include "studio.h"
#include "studio_config_sandbox.h"
#include "studio_test_support.h"

namespace {

using test_support::HeadlessImGui;
using test_support::ScopedConfig;
using test_support::TempDir;
namespace fs = std::filesystem;

[[maybe_unused]] ::testing::Environment* const kConfigEnvironment =
    ::testing::AddGlobalTestEnvironment(new test_support::ConfigEnvironment("ui"));

studio::StudioOptions testOptions(double autosave_seconds = 30.0) {
  studio::StudioOptions options;
  options.popups = false;
  options.autosave_seconds = autosave_seconds;
  return options;
}

void frames(studio::Studio& app, int n, double seconds = 1.0 / 60.0) {
  for (int i = 0; i < n; ++i)
    app.frameTick(seconds);
}

// A left-button drag across the UV view's lower-left quadrant painting region 0: one stroke, one undo step.
void paintDrag(studio::Studio& app) {
  app.brush().region = 0;
  app.brush().strength = 1.0f;
  app.brush().hardness = 0.6f;
  app.brush().radius = 0.04f;
  for (int i = 0; i <= 10; ++i) {
    const glm::vec2 p = app.uvToScreen({0.30f + 0.015f * i, 0.30f});
    HeadlessImGui::mouse(p.x, p.y, true);
    app.frameTick(1.0 / 60.0);
  }
  HeadlessImGui::mouse(5.0f, 300.0f, false);
  app.frameTick(1.0 / 60.0);
}

// Opens a collapsing header of the sidebar ("Tools" window) as a click would, so its panel draws next frame.
void openSidebarHeader(const char* label) {
  ImGuiWindow* window = ImGui::FindWindowByName("Tools");
  ASSERT_NE(window, nullptr);
  window->StateStorage.SetInt(window->GetID(label), 1);
}

// Index of the rig shape called `name` (the Basis panel's pose index).
int shapeIndex(const studio::Document& doc, const std::string& name) {
  for (size_t i = 0; i < doc.project.rig.shapes.size(); ++i)
    if (doc.project.rig.shapes[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "the sample has no shape " << name;
  return 0;
}

bool waitUntil(const std::function<bool()>& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done() && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return done();
}

// [SECTION] Basis

TEST(StudioProject, BasisEditUseCurrentFrameUndoAndErrors) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 2);
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();
  studio::Document& doc = *app.document();
  const Eigen::MatrixXf weights_before = app.solve()->weights;
  const int kBlink = shapeIndex(doc, "blink");
  const int other = kBlink == 0 ? 1 : 0;
  const engine::BasisFrames blink = app.basisPose(kBlink);
  EXPECT_EQ(blink.take.filename(), "training.c3d");
  EXPECT_EQ(blink.first, 10);
  EXPECT_FALSE(doc.undo.isModified());

  // Map "blink" to the training take's neutral frame: its basis column becomes the neutral, so the solve changes.
  const std::uint64_t solves_before = app.solvesStarted();
  ASSERT_TRUE(app.setBasisPose(kBlink, {blink.take, 0, 0})) << app.error();
  EXPECT_TRUE(doc.undo.isModified()) << "a basis edit marks the document dirty";
  EXPECT_EQ(doc.project.basis_shapes.at("blink").first, 0);
  frames(app, 1);
  // (counted, not caught running: the sample's solve can finish within the frame)
  EXPECT_GT(app.solvesStarted(), solves_before) << "the basis edit re-runs the solve";
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 1);
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();
  EXPECT_GT((app.solve()->weights - weights_before).cwiseAbs().maxCoeff(), 0.05f)
      << "the re-solve used the edited basis (prepareRetarget ran again)";

  // Undo gives the original basis and, re-solved, the original weights.
  ASSERT_TRUE(doc.undo.undo());
  EXPECT_EQ(doc.project.basis_shapes.at("blink").first, 10);
  EXPECT_FALSE(doc.undo.isModified());
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 1);
  ASSERT_TRUE(app.hasSolve());
  EXPECT_LT((app.solve()->weights - weights_before).cwiseAbs().maxCoeff(), 1e-5f);

  // "Use current frame": the timeline's take and frame.
  app.clock().seek(120);
  ASSERT_TRUE(app.useCurrentFrame(other)) << app.error();
  const engine::BasisFrames used = app.basisPose(other);
  EXPECT_EQ(used.take, doc.project.takes[0]);
  EXPECT_EQ(used.first, 120);
  EXPECT_EQ(used.last, 120);
  // Selecting a pose on the timeline's take seeks the timeline to it.
  app.clock().seek(3);
  app.selectBasisPose(other);
  EXPECT_EQ(app.clock().frame(), 120);
  EXPECT_EQ(app.selectedBasisPose(), other);
  frames(app, 3); // the panel draws (the header is closed by default, so this checks the frame path only)

  // Errors: a frame past the timeline take's end, a reversed range, an unknown pose.
  const int frame_count = app.clock().frameCount();
  EXPECT_FALSE(app.setBasisPose(2, {doc.project.takes[0], frame_count, frame_count}));
  EXPECT_NE(app.error().find("out of range"), std::string::npos) << app.error();
  EXPECT_NE(app.error().find(doc.project.takes[0].string()), std::string::npos) << app.error();
  EXPECT_FALSE(app.setBasisPose(2, {doc.project.takes[0], 5, 4}));
  EXPECT_NE(app.error().find("5..4"), std::string::npos) << app.error();
  EXPECT_FALSE(app.setBasisPose(999, {doc.project.takes[0], 1, 1}));

  // A pose on the training take (not on the timeline): selecting it reads the take for the preview, after which
  // its length is known too.
  openSidebarHeader("Basis");
  openSidebarHeader("Markers");
  app.selectBasisPose(studio::Studio::kNeutralPose);
  ASSERT_TRUE(waitUntil([&] { return !app.readingBasisTake(); }, 30.0));
  frames(app, 3); // the Basis panel with the pose editor and the preview of the training frame's markers
  engine::TakeCache cache;
  engine::Status status;
  const engine::Take* training = cache.get(blink.take, status);
  ASSERT_NE(training, nullptr) << status.text();
  const int training_frames = training->frameCount();
  EXPECT_FALSE(app.setBasisPose(kBlink, {blink.take, training_frames + 3, training_frames + 3}));
  EXPECT_NE(app.error().find("the take has " + std::to_string(training_frames) + " frames"), std::string::npos)
      << app.error();
  EXPECT_TRUE(app.setBasisPose(kBlink, {blink.take, training_frames - 1, training_frames - 1})) << app.error();
}

TEST(StudioProject, BasisOutOfRangeOnAnUnreadTakeIsReportedByTheSolve) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 1);
  // The training take was never read by the panel: the edit is accepted and prepareRetarget names the problem.
  const engine::BasisFrames blink = app.basisPose(0);
  ASSERT_TRUE(app.setBasisPose(0, {blink.take, 100000, 100000}));
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 1);
  ASSERT_TRUE(app.solve().has_value());
  EXPECT_FALSE(app.solve()->status.ok());
  EXPECT_NE(app.error().find("100000"), std::string::npos) << app.error();
  EXPECT_NE(app.error().find("training.c3d"), std::string::npos) << app.error();
  frames(app, 3); // the error banner and "solve failed" draw without a crash
}

// [SECTION] Save As and the guard

TEST(StudioProject, SaveAsWritesMasksAndProjectElsewhereAndReloadsTheSame) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  const std::string original_text = test_support::readText(project);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  frames(app, 2);
  studio::Document& doc = *app.document();
  paintDrag(app);
  ASSERT_TRUE(app.addRegion("nose"));
  const int kBlink = shapeIndex(doc, "blink");
  ASSERT_TRUE(app.setBasisPose(kBlink, {app.basisPose(kBlink).take, 11, 12}));
  frames(app, 1);
  ASSERT_TRUE(doc.undo.isModified());
  const std::vector<float> painted = doc.masks.image.data;
  const fs::path neutral = doc.project.rig.neutral;
  const std::vector<fs::path> takes = doc.project.takes;

  // Through the Save As dialog: a new file in another folder.
  const fs::path copy_dir = config.dir / "elsewhere" / "copy";
  fs::create_directories(copy_dir);
  app.showSaveAsDialog();
  ASSERT_TRUE(app.fileBrowser().visible());
  EXPECT_EQ(app.fileBrowser().mode(), studio::FileBrowser::Mode::kSave);
  frames(app, 2); // the dialog draws
  app.fileBrowser().setTypedPath((copy_dir / "face").string());
  ASSERT_TRUE(app.fileBrowser().submit().has_value()) << app.fileBrowser().error();
  frames(app, 1);
  const fs::path saved = copy_dir / "face.json"; // ".json" appended
  ASSERT_TRUE(fs::exists(saved)) << app.error();
  EXPECT_EQ(doc.project.file, saved);
  EXPECT_FALSE(doc.undo.isModified());
  EXPECT_EQ(test_support::readText(project), original_text) << "Save As leaves the original project alone";
  EXPECT_TRUE(fs::exists(copy_dir / "masks" / "nose.png"));

  // Paths in the new file are relative to its folder and resolve to the same files.
  const nlohmann::json json = nlohmann::json::parse(test_support::readText(saved));
  const std::string neutral_text = json["rig"]["neutral"].get<std::string>();
  EXPECT_FALSE(fs::path(neutral_text).is_absolute()) << neutral_text;
  std::unique_ptr<studio::Document> reloaded;
  const engine::Status status = studio::loadDocument(saved, reloaded);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(reloaded->project.rig.neutral, neutral);
  EXPECT_EQ(reloaded->project.takes, takes);
  EXPECT_EQ(reloaded->masks.region_names, doc.masks.region_names);
  EXPECT_EQ(reloaded->project.basis_shapes.at("blink").first, 11);
  EXPECT_EQ(reloaded->project.basis_shapes.at("blink").last, 12);
  ASSERT_EQ(reloaded->masks.image.data.size(), painted.size());
  float worst = 0.0f;
  for (size_t i = 0; i < painted.size(); ++i)
    worst = std::max(worst, std::abs(reloaded->masks.image.data[i] - painted[i]));
  EXPECT_LE(worst, 1e-4f) << "16-bit PNG masks";
  EXPECT_EQ(app.recentProjects().entries().front(), saved);

  // Saving over an existing file asks first.
  app.showSaveAsDialog();
  app.fileBrowser().setTypedPath(saved.string());
  EXPECT_FALSE(app.fileBrowser().submit().has_value());
  ASSERT_TRUE(app.fileBrowser().replacePending().has_value());
  EXPECT_EQ(*app.fileBrowser().replacePending(), saved);
  EXPECT_FALSE(app.fileBrowser().confirmReplace(false).has_value());
  app.fileBrowser().close();

  // A path that cannot be written: the error names it, nothing crashes, the document stays as it was.
  const fs::path blocker = config.dir.write("blocker", "a file, not a folder");
  EXPECT_FALSE(app.saveAs(blocker / "p.json"));
  EXPECT_NE(app.error().find(blocker.string()), std::string::npos) << app.error();
  EXPECT_EQ(doc.project.file, saved);
  frames(app, 2);
}

// The studio cannot edit a region's include/exclude lists (region_influence.h), but saving must not drop them.
TEST(StudioProject, SavingKeepsTheRegionsIncludeAndExcludeLists) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  nlohmann::json json = nlohmann::json::parse(test_support::readText(project));
  json["masks"][0]["exclude"] = {"blink"};
  json["masks"][1]["include"] = {"jawOpen"};
  config.dir.write(fs::relative(project, config.dir.path()).string(), json.dump(2));
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  frames(app, 2);
  paintDrag(app);
  ASSERT_TRUE(app.save()) << app.error();
  const nlohmann::json saved = nlohmann::json::parse(test_support::readText(project));
  EXPECT_EQ(saved["masks"][0]["exclude"], nlohmann::json({"blink"})) << saved["masks"].dump();
  EXPECT_EQ(saved["masks"][1]["include"], nlohmann::json({"jawOpen"})) << saved["masks"].dump();
  EXPECT_FALSE(saved["masks"][2].contains("include") || saved["masks"][2].contains("exclude"));
}

TEST(StudioProject, UnsavedChangesGuardOnQuitAndOnOpen) {
  ScopedConfig config;
  const fs::path a = test_support::writeSample(config.dir);
  engine::SampleProjectSummary summary;
  ASSERT_TRUE(engine::writeSampleProject(config.dir / "second", &summary).ok());
  const fs::path b = summary.project;
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(a)) << app.error();
  frames(app, 2);

  // Nothing unsaved: opening goes ahead at the next frame.
  app.requestOpen(b);
  frames(app, 1);
  ASSERT_NE(app.document(), nullptr);
  EXPECT_EQ(app.document()->project.file, b);
  ASSERT_TRUE(app.addRegion("nose"));

  // Quit: Cancel keeps running, Save saves and quits.
  app.requestQuit();
  EXPECT_FALSE(app.quitRequested());
  EXPECT_EQ(app.pendingGuard(), studio::GuardAction::kQuit);
  frames(app, 2);
  app.resolveGuard(studio::GuardChoice::kCancel);
  EXPECT_EQ(app.pendingGuard(), studio::GuardAction::kNone);
  EXPECT_FALSE(app.quitRequested());

  // Open (a drop, the Open dialog, Open Recent): asks first; Cancel keeps the document, Discard opens.
  app.requestOpen(a);
  frames(app, 1);
  EXPECT_EQ(app.pendingGuard(), studio::GuardAction::kOpen);
  EXPECT_EQ(app.document()->project.file, b);
  app.resolveGuard(studio::GuardChoice::kCancel);
  frames(app, 2);
  EXPECT_EQ(app.document()->project.file, b);
  EXPECT_EQ(app.document()->regionCount(), 5);
  app.requestOpen(a);
  frames(app, 1);
  app.resolveGuard(studio::GuardChoice::kDiscard);
  frames(app, 1);
  EXPECT_EQ(app.document()->project.file, a);
  std::unique_ptr<studio::Document> b_on_disk;
  ASSERT_TRUE(studio::loadDocument(b, b_on_disk).ok());
  EXPECT_EQ(b_on_disk->regionCount(), 4) << "discarded, not saved";

  // Save and quit.
  ASSERT_TRUE(app.addRegion("jaw"));
  app.requestQuit();
  app.resolveGuard(studio::GuardChoice::kSave);
  EXPECT_TRUE(app.quitRequested());
  std::unique_ptr<studio::Document> a_on_disk;
  ASSERT_TRUE(studio::loadDocument(a, a_on_disk).ok());
  EXPECT_EQ(a_on_disk->masks.region_names.back(), "jaw");
}

// [SECTION] Recent projects

TEST(StudioProject, RecentProjectsPersistAcrossSessionsInTheConfigFolder) {
  ScopedConfig config;
  const fs::path a = test_support::writeSample(config.dir);
  engine::SampleProjectSummary summary;
  ASSERT_TRUE(engine::writeSampleProject(config.dir / "second", &summary).ok());
  const fs::path b = summary.project;
  EXPECT_EQ(engine::configDirectory(), config.config());
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions());
    ASSERT_TRUE(app.openProject(a)) << app.error();
    ASSERT_TRUE(app.openProject(b)) << app.error();
    ASSERT_TRUE(app.openProject(a)) << app.error();
    EXPECT_EQ(app.recentProjects().entries(), (std::vector<fs::path>{a, b}));
    EXPECT_FALSE(app.openProject(config.dir / "missing.json"));
    EXPECT_EQ(app.recentProjects().entries().size(), 2u) << "a project that did not open is not remembered";
  }
  const fs::path file = config.config() / "recent.json";
  ASSERT_TRUE(fs::exists(file));
  // A new session reads it back.
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions());
    frames(app, 2);
    EXPECT_EQ(app.recentProjects().entries(), (std::vector<fs::path>{a, b}));
    EXPECT_TRUE(app.error().empty()) << app.error();
  }
  // A missing project is pruned on request, and a broken list is reported, not fatal.
  fs::remove(b);
  engine::RecentProjects recent(file);
  ASSERT_TRUE(recent.load().ok());
  EXPECT_EQ(recent.pruneMissing(), 1);
  EXPECT_EQ(recent.entries(), (std::vector<fs::path>{a}));
  std::ofstream(file) << "{ not json";
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions());
    frames(app, 2);
    EXPECT_NE(app.error().find(file.string()), std::string::npos) << app.error();
    EXPECT_TRUE(app.recentProjects().entries().empty());
    ASSERT_TRUE(app.openProject(a)) << app.error();
    EXPECT_EQ(app.recentProjects().entries(), (std::vector<fs::path>{a}));
  }
  ASSERT_TRUE(recent.load().ok()) << "the list was rewritten whole (atomically)";
}

TEST(RecentProjects, KeepsTenMostRecentFirstWithoutDuplicates) {
  TempDir dir;
  engine::RecentProjects recent(dir / "cfg" / "recent.json");
  for (int i = 0; i < 12; ++i)
    recent.add(dir / (std::to_string(i) + ".json").insert(0, 1, 'p')); // (GCC 12 -Wrestrict misfires on "p" + s)
  recent.add(dir / "sub" / ".." / "p5.json");                          // the same file, spelled differently
  ASSERT_EQ(recent.entries().size(), 10u);
  EXPECT_EQ(recent.entries()[0], dir / "p5.json");
  EXPECT_EQ(recent.entries()[1], dir / "p11.json");
  EXPECT_EQ(recent.entries()[9], dir / "p2.json") << "p5 moved to the front, so p2 still fits";
  ASSERT_TRUE(recent.save().ok());
  engine::RecentProjects again(dir / "cfg" / "recent.json");
  ASSERT_TRUE(again.load().ok());
  EXPECT_EQ(again.entries(), recent.entries());
  EXPECT_TRUE(again.remove(dir / "p11.json"));
  EXPECT_FALSE(again.remove(dir / "p11.json"));
  // Wrong format: named.
  const fs::path other = dir.write("other.json", R"({"format": "something-else", "projects": []})");
  engine::RecentProjects wrong(other);
  const engine::Status status = wrong.load();
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, other.string());
}

// [SECTION] Autosave and recovery

TEST(StudioProject, AutosaveAfterNSecondsOfUnsavedMasksAndRecoverOnReopen) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  std::vector<float> saved_masks, painted;
  std::vector<std::string> painted_names;
  fs::path recovery;
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions(5.0));
    ASSERT_TRUE(app.openProject(project)) << app.error();
    frames(app, 2);
    EXPECT_FALSE(app.recoveryOffered());
    recovery = app.recoveryFile();
    EXPECT_EQ(recovery.parent_path(), config.config() / "recovery");
    studio::Document& doc = *app.document();
    saved_masks = doc.masks.image.data;
    paintDrag(app);
    ASSERT_TRUE(app.addRegion("nose"));
    ASSERT_TRUE(doc.undo.isModified());
    painted = doc.masks.image.data;
    painted_names = doc.masks.region_names;
    // 4 s of unsaved state: not yet; the 5th second: written (in the background).
    frames(app, 4, 1.0);
    ASSERT_TRUE(app.waitForAutosave(test_support::kJobWaitSeconds));
    EXPECT_FALSE(fs::exists(recovery)) << "autosaved before N seconds";
    frames(app, 1, 1.0);
    ASSERT_TRUE(app.waitForAutosave(test_support::kJobWaitSeconds));
    frames(app, 1, 0.0);
    ASSERT_TRUE(fs::exists(recovery)) << app.error();
    fs::path owner;
    engine::MaskSet masks;
    ASSERT_TRUE(engine::readMaskRecovery(recovery, owner, masks).ok());
    EXPECT_EQ(owner, project);
    EXPECT_TRUE(masks.image.data == painted) << "the recovery file holds the masks bit for bit";
    EXPECT_EQ(masks.region_names, painted_names);
    // The studio goes away without saving (a crash, as far as the files know).
  }
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions(5.0));
    ASSERT_TRUE(app.openProject(project)) << app.error();
    frames(app, 2);
    ASSERT_TRUE(app.recoveryOffered());
    studio::Document& doc = *app.document();
    EXPECT_TRUE(doc.masks.image.data == saved_masks) << "opened as saved until the user answers";
    frames(app, 10, 1.0); // no autosave over the offered file meanwhile
    ASSERT_TRUE(app.recoverMasks()) << app.error();
    EXPECT_TRUE(doc.masks.image.data == painted) << "recovery restores the masks exactly";
    EXPECT_EQ(doc.masks.region_names, painted_names);
    EXPECT_TRUE(doc.undo.isModified()) << "recovered masks are not saved yet";
    frames(app, 3);
    EXPECT_EQ(renderer.mask_regions, 5);
    EXPECT_EQ(doc.marker_weights.cols(), 5);
    EXPECT_TRUE(fs::exists(recovery)) << "kept until the masks are saved";
    // One undo step back to the saved masks.
    ASSERT_TRUE(doc.undo.undo());
    EXPECT_TRUE(doc.masks.image.data == saved_masks);
    ASSERT_TRUE(doc.undo.redo());
    ASSERT_TRUE(app.save()) << app.error();
    EXPECT_FALSE(fs::exists(recovery)) << "saving removes the recovery file";
  }
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions(5.0));
    ASSERT_TRUE(app.openProject(project)) << app.error();
    EXPECT_FALSE(app.recoveryOffered());
    EXPECT_EQ(app.document()->regionCount(), 5);
  }
}

TEST(StudioProject, DiscardedOrOutdatedRecoveryIsNotRestored) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  fs::path recovery;
  std::vector<float> saved_masks;
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions(1.0));
    ASSERT_TRUE(app.openProject(project)) << app.error();
    frames(app, 2);
    saved_masks = app.document()->masks.image.data;
    paintDrag(app);
    frames(app, 2, 1.0);
    ASSERT_TRUE(app.waitForAutosave(test_support::kJobWaitSeconds));
    recovery = app.recoveryFile();
    ASSERT_TRUE(fs::exists(recovery));
  }
  {
    HeadlessImGui imgui;
    render::MockRenderer renderer;
    studio::Studio app(renderer, testOptions(1.0));
    ASSERT_TRUE(app.openProject(project)) << app.error();
    ASSERT_TRUE(app.recoveryOffered());
    app.discardRecovery();
    EXPECT_FALSE(app.recoveryOffered());
    EXPECT_FALSE(fs::exists(recovery)) << "discarding removes the recovery file";
    EXPECT_TRUE(app.document()->masks.image.data == saved_masks);
    // Undoing back to the saved masks removes what was autosaved since.
    frames(app, 2); // lays out the UV view
    paintDrag(app);
    frames(app, 2, 1.0);
    ASSERT_TRUE(app.waitForAutosave(test_support::kJobWaitSeconds));
    ASSERT_TRUE(fs::exists(recovery));
    ASSERT_TRUE(app.document()->undo.undo());
    frames(app, 1);
    EXPECT_FALSE(fs::exists(recovery));
    // A recovery file older than the project (saved since, e.g. by the CLI) is not offered.
    paintDrag(app);
    frames(app, 2, 1.0);
    ASSERT_TRUE(app.waitForAutosave(test_support::kJobWaitSeconds));
    ASSERT_TRUE(fs::exists(recovery));
  }
  fs::last_write_time(project, fs::last_write_time(recovery) + std::chrono::seconds(5));
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions(1.0));
  ASSERT_TRUE(app.openProject(project)) << app.error();
  EXPECT_FALSE(app.recoveryOffered());
  // A damaged recovery file: offered (it is newer), but recovering reports it and changes nothing.
  std::ofstream(recovery, std::ios::binary) << "MBMASKR1garbage";
  fs::last_write_time(recovery, fs::last_write_time(project) + std::chrono::seconds(5));
  ASSERT_TRUE(app.openProject(project)) << app.error();
  ASSERT_TRUE(app.recoveryOffered());
  EXPECT_FALSE(app.recoverMasks());
  EXPECT_NE(app.error().find(recovery.string()), std::string::npos) << app.error();
  EXPECT_TRUE(app.document()->masks.image.data == saved_masks);
  frames(app, 2);
}

TEST(MaskRecovery, RoundTripIsExactAndDamageIsNamed) {
  TempDir dir;
  engine::MaskSet masks;
  masks.region_names = {"a", "b"};
  masks.image = engine::MaskImage(3, 2, 2);
  for (size_t i = 0; i < masks.image.data.size(); ++i)
    masks.image.data[i] = 1.0f / static_cast<float>(i + 3); // not representable in 16 bits
  const fs::path file = engine::maskRecoveryPath(dir.path(), dir / "p.json");
  EXPECT_EQ(file, engine::maskRecoveryPath(dir.path(), dir / "x" / ".." / "p.json")) << "one file per project";
  EXPECT_NE(file, engine::maskRecoveryPath(dir.path(), dir / "q.json"));
  ASSERT_TRUE(engine::writeMaskRecovery(file, dir / "p.json", masks).ok());
  fs::path owner;
  engine::MaskSet back;
  ASSERT_TRUE(engine::readMaskRecovery(file, owner, back).ok());
  EXPECT_EQ(owner, dir / "p.json");
  EXPECT_EQ(back.region_names, masks.region_names);
  EXPECT_TRUE(back.image.data == masks.image.data);
  // Truncated by one byte.
  const std::string bytes = test_support::readText(file);
  std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() - 1);
  engine::Status status = engine::readMaskRecovery(file, owner, back);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.text().find("truncated"), std::string::npos) << status.text();
  std::ofstream(file, std::ios::binary) << "PNG?";
  status = engine::readMaskRecovery(file, owner, back);
  EXPECT_NE(status.text().find("not a mask recovery file"), std::string::npos) << status.text();
}

// [SECTION] Open dialog

TEST(FileBrowser, ListsFoldersThenJsonFilesAndOpensThroughTheStudio) {
  ScopedConfig config;
  const fs::path project = test_support::writeSample(config.dir);
  const fs::path folder = project.parent_path();
  config.dir.write("sample/.hidden.json", "{}");
  config.dir.write("sample/notes.txt", "x");
  config.dir.write("sample/b.mocapblend.json", "{}");
  std::vector<studio::FileEntry> entries;
  ASSERT_TRUE(studio::FileBrowser::list(folder, entries).ok());
  std::vector<std::string> names;
  for (const auto& entry : entries)
    names.push_back((entry.folder ? "/" : "") + entry.name);
  EXPECT_EQ(names, (std::vector<std::string>{"/masks", "/rig", "/takes", "b.mocapblend.json", "project.json"}));
  const engine::Status missing = studio::FileBrowser::list(folder / "nope", entries);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.text().find("nope"), std::string::npos);

  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  app.showOpenDialog();
  studio::FileBrowser& browser = app.fileBrowser();
  ASSERT_TRUE(browser.visible());
  frames(app, 2);
  // A folder typed in the path field is entered; a missing file is an error in the dialog.
  browser.setTypedPath(folder.string());
  EXPECT_FALSE(browser.submit().has_value());
  EXPECT_EQ(browser.folder(), folder);
  browser.setTypedPath("nothing.json");
  EXPECT_FALSE(browser.submit().has_value());
  EXPECT_NE(browser.error().find("no such file"), std::string::npos);
  frames(app, 2); // the error shows in the dialog
  browser.setTypedPath("project.json");
  ASSERT_TRUE(browser.submit().has_value());
  EXPECT_FALSE(browser.visible());
  frames(app, 2); // the dialog hands the file to requestOpen; the next frame opens it
  ASSERT_NE(app.document(), nullptr) << app.error();
  EXPECT_EQ(app.document()->project.file, project);
}

// [SECTION] Place markers

TEST(StudioProject, PlaceMarkersButtonSetsUvsUndoablyAndResolves) {
  ScopedConfig config;
  const fs::path sample = test_support::writeSample(config.dir);
  // The sample without marker UVs, as before `place-markers`.
  nlohmann::json json = nlohmann::json::parse(test_support::readText(sample));
  const nlohmann::json true_uv = json["markers"]["uv"];
  json["markers"]["uv"] = nlohmann::json::object();
  const fs::path project = sample.parent_path() / "unplaced.json";
  std::ofstream(project) << json.dump(2);
  HeadlessImGui imgui;
  render::MockRenderer renderer;
  studio::Studio app(renderer, testOptions());
  ASSERT_TRUE(app.openProject(project)) << app.error();
  frames(app, 2);
  studio::Document& doc = *app.document();
  ASSERT_FALSE(doc.markers_complete);
  ASSERT_TRUE(doc.project.marker_uv.empty());

  openSidebarHeader("Markers");
  frames(app, 1);
  ASSERT_TRUE(app.placeMarkers());
  EXPECT_FALSE(app.placeMarkers()) << "one placement at a time";
  frames(app, 2); // the progress bar draws while it runs
  ASSERT_TRUE(app.waitForPlacement(test_support::kJobWaitSeconds));
  frames(app, 1);
  ASSERT_EQ(doc.project.marker_uv.size(), doc.project.face_markers.size()) << app.error();
  EXPECT_TRUE(doc.markers_complete);
  EXPECT_TRUE(doc.undo.isModified());
  EXPECT_EQ(renderer.marker_count, doc.project.face_markers.size());
  // The same as the engine's placement of the same input (what `mocapblend place-markers` writes) ...
  engine::TakeCache cache;
  Eigen::MatrixXd S;
  engine::HeadStabilizer stabilizer;
  ASSERT_TRUE(engine::buildBasis(doc.project, cache, true, S, stabilizer).ok());
  engine::MarkerPlacement expected;
  const Eigen::Matrix3Xd markers = Eigen::Map<const Eigen::Matrix3Xd>(S.data(), 3, S.rows() / 3);
  const std::vector<bool> paintable =
      doc.rig.paintable_faces.empty() ? std::vector<bool>(doc.rig.neutral.faceCount(), true) : doc.rig.paintable_faces;
  ASSERT_TRUE(engine::placeMarkers(doc.rig.neutral, paintable, markers, {}, expected).ok());
  // The Markers panel gives the RMS with its unit: the mesh's (placeMarkers measures on the rig), not millimetres.
  char rms[64];
  std::snprintf(rms, sizeof rms, "RMS %.3g mesh units", expected.rms);
  EXPECT_NE(app.placementSummary().find(rms), std::string::npos) << app.placementSummary();
  // ... and close to where the sample generator put the markers.
  double worst = 0.0;
  for (size_t q = 0; q < doc.project.face_markers.size(); ++q) {
    const std::string& name = doc.project.face_markers[q];
    const Eigen::Vector2d uv = doc.project.marker_uv.at(name);
    EXPECT_EQ(uv, expected.uv[q]) << name;
    const Eigen::Vector2d truth(true_uv[name][0].get<double>(), true_uv[name][1].get<double>());
    worst = std::max(worst, (uv - truth).norm());
  }
  EXPECT_LT(worst, 0.02) << "placed UVs are off the generator's";
  // The solve restarts with the new marker weights.
  frames(app, 1);
  ASSERT_TRUE(app.waitForSolve(test_support::kJobWaitSeconds));
  frames(app, 1);
  ASSERT_TRUE(app.hasSolve()) << app.solve()->status.text();

  ASSERT_TRUE(doc.undo.undo());
  frames(app, 1);
  EXPECT_TRUE(doc.project.marker_uv.empty());
  EXPECT_FALSE(doc.markers_complete);
  ASSERT_TRUE(doc.undo.redo());
  frames(app, 1);
  EXPECT_TRUE(doc.markers_complete);
  // Saved, the UVs are in the project file.
  ASSERT_TRUE(app.save()) << app.error();
  engine::Project reread;
  ASSERT_TRUE(engine::readProject(project, reread).ok());
  EXPECT_EQ(reread.marker_uv.size(), doc.project.face_markers.size());
}

} // namespace
