// engine::ProjectSession on the bundled sample: every operation pushes one named undo step, undo restores the state
// exactly (masks bit for bit, names, the project's poses and UVs), redo re-applies it, the revisions move only for
// the parts that changed, and a save reopens as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/mask/marker_region_weights.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project_marker_placement.h"
#include "engine/project/project_session.h"
#include "engine/sample/sample_project.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using engine::ProjectSession;

// The sample, written once for the whole suite (opening a session only reads it).
class ProjectSessionTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new test_support::TempDir();
    engine::SampleProjectSummary summary;
    const engine::Status status = engine::writeSampleProject(dir_->path() / "sample", &summary);
    ASSERT_TRUE(status.ok()) << status.text();
    project_ = summary.project;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    const engine::Status status = engine::openProjectSession(project_, session_);
    ASSERT_TRUE(status.ok()) << status.text();
  }

  // A few dabs of `region` around uv (u, 0.6), one stroke.
  bool paint(int region, float u) {
    engine::Brush brush;
    brush.region = region;
    brush.strength = 1.0f;
    brush.radius = 0.04f;
    if (!session_->beginStroke(brush, false).ok()) return false;
    std::vector<engine::StrokeSample> samples(3);
    for (int i = 0; i < 3; ++i)
      samples[static_cast<size_t>(i)].uv = Eigen::Vector2f(u + 0.02f * static_cast<float>(i), 0.6f);
    EXPECT_TRUE(session_->feedStroke(samples).ok());
    return session_->endStroke();
  }
  // A face marker with a UV inside the paintable layout.
  int interiorMarker() const {
    for (int q = 0; q < static_cast<int>(session_->marker_points.size()); ++q)
      if (session_->marker_points[q].face >= 0 && std::abs(session_->marker_uv(q, 0) - 0.4f) < 0.08f &&
          std::abs(session_->marker_uv(q, 1) - 0.55f) < 0.15f)
        return q;
    return -1;
  }

  static test_support::TempDir* dir_;
  static fs::path project_;
  std::unique_ptr<ProjectSession> session_;
};
test_support::TempDir* ProjectSessionTest::dir_ = nullptr;
fs::path ProjectSessionTest::project_;

// Everything an edit may change, compared exactly.
struct State {
  std::vector<float> mask_data;
  int width = 0, height = 0, regions = 0;
  std::vector<std::string> names;
  std::vector<engine::KeptMaskFile> unreadable;
  engine::BasisFrames basis_neutral;
  std::map<std::string, engine::BasisFrames> basis_shapes;
  std::map<std::string, Eigen::Vector2d> marker_uv;
  Eigen::MatrixXf vertex_weights, marker_weights;

  static State of(const ProjectSession& s) {
    return {s.masks.image.data,   s.masks.width(),    s.masks.height(),        s.regionCount(),
            s.masks.region_names, s.unreadable_masks, s.project.basis_neutral, s.project.basis_shapes,
            s.project.marker_uv,  s.vertex_weights,   s.marker_weights};
  }
  bool operator==(const State& o) const {
    return mask_data == o.mask_data && width == o.width && height == o.height && regions == o.regions &&
           names == o.names && unreadable == o.unreadable && basis_neutral == o.basis_neutral &&
           basis_shapes == o.basis_shapes && marker_uv == o.marker_uv && vertex_weights == o.vertex_weights &&
           marker_weights == o.marker_weights;
  }
};

// Runs an edit and checks its one undo step: the label, the state after undo (exactly the state before), after redo
// (exactly the state after the edit) and the parts whose revisions moved at each of the three.
void expectOneStep(ProjectSession& s, const std::string& label, unsigned parts, const std::function<void()>& edit) {
  SCOPED_TRACE(label);
  const State before = State::of(s);
  const int steps = s.undo.undoCount();
  const auto moved = [&](const engine::SessionRevisions& r0) {
    const engine::SessionRevisions& r = s.revisions();
    unsigned out = 0;
    if (r.masks != r0.masks) out |= engine::kPartMasks;
    if (r.regions != r0.regions) out |= engine::kPartRegions;
    if (r.markers != r0.markers) out |= engine::kPartMarkers;
    if (r.basis != r0.basis) out |= engine::kPartBasis;
    if (r.file != r0.file) out |= engine::kPartFile;
    return out;
  };
  engine::SessionRevisions r0 = s.revisions();
  edit();
  EXPECT_EQ(s.undo.undoCount(), steps + 1) << "one step";
  EXPECT_EQ(s.undo.undoLabel(), label);
  EXPECT_EQ(moved(r0), parts) << "the edit";
  EXPECT_GT(s.revisions().steps, r0.steps) << "a step";
  const bool weights = parts & (engine::kPartMasks | engine::kPartRegions | engine::kPartMarkers);
  EXPECT_EQ(s.revisions().mask_weights != r0.mask_weights, weights);
  EXPECT_EQ(s.revisions().project != r0.project, (parts & (engine::kPartMarkers | engine::kPartBasis)) != 0);
  const State after = State::of(s);
  EXPECT_FALSE(after == before) << "the edit changed something";

  r0 = s.revisions();
  ASSERT_TRUE(s.undo.undo());
  EXPECT_TRUE(State::of(s) == before) << "undo restores the state exactly";
  EXPECT_EQ(moved(r0), parts) << "undo";
  EXPECT_GT(s.revisions().steps, r0.steps);
  EXPECT_EQ(s.revisions().mask_weights != r0.mask_weights, weights);
  r0 = s.revisions();
  ASSERT_TRUE(s.undo.redo());
  EXPECT_TRUE(State::of(s) == after) << "redo re-applies it exactly";
  EXPECT_EQ(moved(r0), parts) << "redo";
  EXPECT_GT(s.revisions().steps, r0.steps);
}

// [SECTION] Open

TEST_F(ProjectSessionTest, OpenBuildsTheDerivedDataAsRevisionOne) {
  const ProjectSession& s = *session_;
  EXPECT_EQ(s.regionCount(), 4);
  EXPECT_TRUE(s.markers_complete);
  EXPECT_EQ(s.vertex_weights.rows(), s.rig.vertexCount());
  EXPECT_EQ(s.vertex_weights.cols(), 4);
  EXPECT_EQ(s.marker_weights.rows(), static_cast<Eigen::Index>(s.project.face_markers.size()));
  EXPECT_EQ(s.influence.rows(), 4);
  EXPECT_FALSE(s.undo.isModified());
  const engine::SessionRevisions& r = s.revisions();
  for (const std::uint64_t part : {r.masks, r.regions, r.mask_weights, r.markers, r.basis, r.project, r.file})
    EXPECT_EQ(part, 1u);
  EXPECT_EQ(s.mask_weights_revision, r.mask_weights) << "the studio's names read the same revisions";
  EXPECT_EQ(s.project_revision, r.project);
  const engine::TexelRect all = s.maskChangeSince(0);
  EXPECT_EQ(all.width(), s.masks.width()) << "a view that saw nothing takes the whole image";
  EXPECT_TRUE(s.maskChangeSince(r.masks).empty());
}

TEST_F(ProjectSessionTest, AMissingMaskOpensItsRegionEmptyWithAWarningAndASaveKeepsItsFile) {
  test_support::TempDir dir;
  fs::copy(project_.parent_path(), dir / "copy", fs::copy_options::recursive);
  const fs::path project = dir / "copy" / "project.json";
  const fs::path left_upper = dir / "copy/masks/left_upper.png";
  fs::remove(left_upper);
  std::unique_ptr<ProjectSession> s;
  ASSERT_TRUE(engine::openProjectSession(project, s).ok());
  ASSERT_EQ(s->mask_warnings.size(), 1u);
  EXPECT_NE(s->mask_warnings[0].find("left_upper.png"), std::string::npos) << s->mask_warnings[0];
  EXPECT_NE(s->mask_warnings[0].find("opens empty"), std::string::npos) << s->mask_warnings[0];
  EXPECT_EQ(s->unreadable_masks, (std::vector<engine::KeptMaskFile>{{"left_upper", left_upper}}));
  // renamed, it keeps its protection; the rename's undo gives the old name back to it
  ASSERT_TRUE(s->renameRegion(0, "brow").ok());
  EXPECT_EQ(s->unreadable_masks, (std::vector<engine::KeptMaskFile>{{"brow", left_upper}}));
  ASSERT_TRUE(s->undo.undo());
  EXPECT_EQ(s->unreadable_masks, (std::vector<engine::KeptMaskFile>{{"left_upper", left_upper}}));
  ASSERT_TRUE(engine::saveProjectSession(*s, project).ok());
  EXPECT_FALSE(fs::exists(dir / "copy/masks/left_upper.png")) << "the missing file stays missing";
  // painting it makes it the user's
  engine::Brush brush;
  brush.region = 0;
  brush.strength = 1.0f;
  ASSERT_TRUE(s->beginStroke(brush, false).ok());
  const engine::StrokeSample sample{Eigen::Vector2f(0.3f, 0.7f)};
  ASSERT_TRUE(s->feedStroke({&sample, 1}).ok());
  ASSERT_TRUE(s->endStroke());
  EXPECT_TRUE(s->unreadable_masks.empty());
  ASSERT_TRUE(engine::saveProjectSession(*s, project).ok());
  EXPECT_TRUE(fs::exists(dir / "copy/masks/left_upper.png"));
}

// [SECTION] One step per operation

TEST_F(ProjectSessionTest, AStrokeIsOneStepOverTheMasks) {
  ProjectSession& s = *session_;
  expectOneStep(s, "Paint region 1", engine::kPartMasks, [&] { ASSERT_TRUE(paint(1, 0.6f)); });
}

TEST_F(ProjectSessionTest, RegionEditsAreOneStepEach) {
  ProjectSession& s = *session_;
  expectOneStep(s, "Add region region5", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.addRegion().ok()); });
  EXPECT_EQ(s.masks.region_names.back(), "region5");
  expectOneStep(s, "Add region brow", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.addRegion("brow").ok()); });
  expectOneStep(s, "Rename region jaw", engine::kPartRegions, [&] { ASSERT_TRUE(s.renameRegion(5, "jaw").ok()); });
  expectOneStep(s, "Remove region right_upper", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.removeRegion(1).ok()); });
  const std::vector<int> order = {4, 3, 2, 1, 0};
  expectOneStep(s, "Reorder regions", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.reorderRegions(order).ok()); });
  EXPECT_EQ(s.masks.region_names.front(), "jaw");
  EXPECT_EQ(s.vertex_weights.cols(), 5);
}

TEST_F(ProjectSessionTest, MarkerEditsAreOneStepEach) {
  ProjectSession& s = *session_;
  const int q = interiorMarker();
  ASSERT_GE(q, 0);
  const std::string name = s.project.face_markers[static_cast<size_t>(q)];
  const Eigen::Vector2d start = s.project.marker_uv.at(name);
  expectOneStep(s, "Move " + name, engine::kPartMarkers, [&] {
    // a drag of several steps is one move
    ASSERT_TRUE(s.beginMarkerMove(q).ok());
    EXPECT_TRUE(s.dragMarker(start + Eigen::Vector2d(0.005, 0.0)));
    EXPECT_FALSE(s.dragMarker(Eigen::Vector2d(1.5, 0.5))) << "off the layout: stays";
    EXPECT_TRUE(s.dragMarker(start + Eigen::Vector2d(0.01, 0.0)));
    EXPECT_TRUE(s.endMarkerMove());
  });
  EXPECT_NEAR(s.project.marker_uv.at(name).x(), start.x() + 0.01, 1e-9);
  EXPECT_NEAR(s.marker_uv(q, 0), start.x() + 0.01, 1e-6);
  // a move back to where it was, or a cancelled one, pushes nothing
  const int steps = s.undo.undoCount();
  ASSERT_TRUE(s.beginMarkerMove(q).ok());
  EXPECT_FALSE(s.endMarkerMove());
  ASSERT_TRUE(s.beginMarkerMove(q).ok());
  EXPECT_TRUE(s.dragMarker(start));
  s.cancelMarkerMove();
  EXPECT_NEAR(s.project.marker_uv.at(name).x(), start.x() + 0.01, 1e-9);
  EXPECT_EQ(s.undo.undoCount(), steps);

  // Place markers: the placement the CLI computes, one step
  engine::MarkerPlacement placement;
  ASSERT_TRUE(engine::placeProjectMarkers(s.project, s.rig.neutral, s.rig.paintable_faces, {}, placement).ok());
  expectOneStep(s, "Place markers", engine::kPartMarkers,
                [&] { ASSERT_TRUE(s.applyMarkerPlacement(s.project.face_markers, placement).ok()); });
  std::vector<std::string> fewer(s.project.face_markers.begin() + 1, s.project.face_markers.end());
  EXPECT_FALSE(s.applyMarkerPlacement(fewer, placement).ok()) << "the markers changed while placing them";
}

TEST_F(ProjectSessionTest, BasisEditsAreOneStepEach) {
  ProjectSession& s = *session_;
  const engine::BasisFrames blink = s.basisPose(0);
  ASSERT_FALSE(blink.take.empty());
  const std::string shape = s.project.rig.shapes[0].name;
  expectOneStep(s, "Basis " + shape, engine::kPartBasis, [&] {
    ASSERT_TRUE(s.setBasisPose(0, {blink.take, 0, 1}, 100).ok());
  });
  expectOneStep(s, shape + " from rig", engine::kPartBasis,
                [&] { ASSERT_TRUE(s.setBasisPose(0, engine::BasisFrames::rig()).ok()); });
  expectOneStep(s, "Basis neutral", engine::kPartBasis, [&] {
    ASSERT_TRUE(s.setBasisPose(ProjectSession::kNeutralPose, {blink.take, 2, 2}).ok());
  });
  const std::map<std::string, engine::BasisFrames> poses = {{s.project.rig.shapes[1].name, {blink.take, 3, 3}},
                                                            {s.project.rig.shapes[2].name, {blink.take, 4, 5}}};
  expectOneStep(s, "Accept 2 suggested poses", engine::kPartBasis,
                [&] { ASSERT_TRUE(s.setBasisShapes(poses, "Accept 2 suggested poses").ok()); });
  // the same pose again: nothing to undo
  const int steps = s.undo.undoCount();
  EXPECT_TRUE(s.setBasisShapes(poses, "again").ok());
  EXPECT_EQ(s.undo.undoCount(), steps);
}

TEST_F(ProjectSessionTest, MaskReplacementsAreOneStepEach) {
  ProjectSession& s = *session_;
  // import: the session's own masks with two regions swapped, exported as a set
  test_support::TempDir dir;
  engine::MaskImage swapped = s.masks.image;
  std::copy(s.masks.image.plane(0), s.masks.image.plane(0) + s.masks.image.texelCount(), swapped.plane(1));
  std::copy(s.masks.image.plane(1), s.masks.image.plane(1) + s.masks.image.texelCount(), swapped.plane(0));
  ASSERT_TRUE(engine::exportMaskImage(swapped, {"a", "b", "c", "d"}, dir / "set").ok());
  expectOneStep(s, "Import masks", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.importMasks(dir / "set").ok()); });
  EXPECT_EQ(s.masks.region_names, (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_FALSE(s.importMasks(dir / "absent").ok());

  // a suggestion: two halves
  const auto region = [](const char* name) {
    engine::SuggestedRegion r;
    r.name = name;
    return r;
  };
  engine::MaskSuggestion suggestion;
  suggestion.regions = {region("left"), region("right")};
  suggestion.masks = engine::MaskImage(s.masks.width(), s.masks.height(), 2);
  for (int y = 0; y < s.masks.height(); ++y)
    for (int x = 0; x < s.masks.width(); ++x)
      suggestion.masks.at(x < s.masks.width() / 2 ? 0 : 1, x, y) = 1.0f;
  expectOneStep(s, "Suggest 2 regions", engine::kPartMasks | engine::kPartRegions,
                [&] { ASSERT_TRUE(s.acceptMaskSuggestion(suggestion, "Suggest 2 regions").ok()); });
  EXPECT_EQ(s.regionCount(), 2);
  engine::MaskSuggestion small;
  small.regions = {region("one")};
  small.masks = engine::MaskImage(8, 8, 1, 1.0f);
  EXPECT_FALSE(s.acceptMaskSuggestion(small, "Suggest 1 region").ok()) << "another resolution";
  EXPECT_EQ(small.masks.data.size(), 64u) << "a refused suggestion keeps its masks";
}

TEST_F(ProjectSessionTest, RefusedEditsPushNothing) {
  ProjectSession& s = *session_;
  EXPECT_FALSE(s.renameRegion(0, "right_upper").ok()) << "taken";
  EXPECT_FALSE(s.renameRegion(0, "a/b").ok()) << "names become file names";
  EXPECT_FALSE(s.renameRegion(9, "x").ok());
  EXPECT_FALSE(s.addRegion("left_upper").ok());
  EXPECT_FALSE(s.removeRegion(4).ok());
  const std::vector<int> not_a_permutation = {0, 0, 1, 2};
  EXPECT_FALSE(s.reorderRegions(not_a_permutation).ok());
  EXPECT_FALSE(s.setBasisPose(0, {s.basisPose(0).take, 5, 2}).ok());
  EXPECT_FALSE(s.setBasisPose(0, {s.basisPose(0).take, 0, 200}, 100).ok()) << "beyond the take";
  EXPECT_FALSE(s.setBasisPose(ProjectSession::kNeutralPose, engine::BasisFrames::rig()).ok());
  EXPECT_FALSE(s.setBasisPose(99, engine::BasisFrames::rig()).ok());
  EXPECT_FALSE(s.moveMarker(0, Eigen::Vector2d(2.0, 2.0)).ok());
  // while a stroke is open, nothing else edits
  engine::Brush brush;
  ASSERT_TRUE(s.beginStroke(brush, false).ok());
  EXPECT_FALSE(s.addRegion().ok());
  EXPECT_FALSE(s.beginMarkerMove(interiorMarker()).ok());
  EXPECT_FALSE(s.beginStroke(brush, false).ok());
  s.cancelStroke();
  EXPECT_EQ(s.undo.undoCount(), 0);
  EXPECT_EQ(s.revisions().latest, 1u) << "nothing changed";
  for (int k = s.regionCount(); k < ProjectSession::kMaxRegions; ++k)
    ASSERT_TRUE(s.addRegion().ok());
  EXPECT_FALSE(s.addRegion().ok()) << ProjectSession::kMaxRegions << " regions at most";
}

// [SECTION] Change notification

TEST_F(ProjectSessionTest, AStrokeUpdatesTheWeightsAtEveryFeedAndTellsWhichTexels) {
  ProjectSession& s = *session_;
  const std::uint64_t seen = s.revisions().masks;
  engine::Brush brush;
  brush.region = 2;
  brush.strength = 1.0f;
  ASSERT_TRUE(s.beginStroke(brush, false).ok());
  std::uint64_t weights = s.revisions().mask_weights;
  for (int i = 0; i < 3; ++i) {
    const engine::StrokeSample sample{Eigen::Vector2f(0.3f + 0.01f * static_cast<float>(i), 0.3f)};
    ASSERT_TRUE(s.feedStroke({&sample, 1}).ok());
    EXPECT_GT(s.revisions().mask_weights, weights) << "feed " << i;
    weights = s.revisions().mask_weights;
    // the incremental weights are the whole recomputation's
    const Eigen::MatrixXf whole = engine::vertexRegionWeights(s.sampling, s.masks.image);
    EXPECT_LT((s.vertex_weights - whole).cwiseAbs().maxCoeff(), 1e-5f);
    const Eigen::MatrixXf markers = engine::markerRegionWeights(s.cells, s.masks.image, s.marker_uv);
    EXPECT_LT((s.marker_weights - markers).cwiseAbs().maxCoeff(), 1e-5f);
  }
  const engine::TexelRect rect = s.maskChangeSince(seen);
  EXPECT_FALSE(rect.empty());
  EXPECT_LT(rect.width(), s.masks.width() / 4) << "only where it painted";
  EXPECT_TRUE(rect.contains(s.masks.image.texelX(0.31f), s.masks.image.texelY(0.3f)));
  ASSERT_TRUE(s.endStroke());
  EXPECT_EQ(s.revisions().basis, 1u);
  EXPECT_EQ(s.revisions().markers, 1u);
  EXPECT_EQ(s.revisions().regions, 1u);
  // a region edit reallocates the image: all of it changed
  const std::uint64_t before_add = s.revisions().masks;
  ASSERT_TRUE(s.addRegion().ok());
  EXPECT_EQ(s.maskChangeSince(before_add).width(), s.masks.width());
}

TEST_F(ProjectSessionTest, AViewTooFarBehindTakesTheWholeImage) {
  ProjectSession& s = *session_;
  const std::uint64_t seen = s.revisions().masks;
  engine::Brush brush;
  brush.strength = 1.0f;
  brush.radius = 0.005f;
  ASSERT_TRUE(s.beginStroke(brush, false).ok());
  for (int i = 0; i < 100; ++i) {
    const engine::StrokeSample sample{Eigen::Vector2f(0.2f, 0.1f + 0.003f * static_cast<float>(i))};
    ASSERT_TRUE(s.feedStroke({&sample, 1}).ok());
  }
  s.cancelStroke();
  EXPECT_EQ(s.revisions().steps, 0u) << "feeds and a cancel are no undo steps";
  const engine::TexelRect all = s.maskChangeSince(seen);
  EXPECT_EQ(all.width(), s.masks.width());
  EXPECT_EQ(all.height(), s.masks.height());
}

// [SECTION] Save

TEST_F(ProjectSessionTest, SaveThenReopenRoundTrips) {
  ProjectSession& s = *session_;
  ASSERT_TRUE(s.addRegion("brow").ok());
  ASSERT_TRUE(paint(4, 0.45f));
  ASSERT_TRUE(s.renameRegion(0, "upper_left").ok());
  const int q = interiorMarker();
  ASSERT_TRUE(s.moveMarker(q, s.project.marker_uv.at(s.project.face_markers[static_cast<size_t>(q)]) +
                                  Eigen::Vector2d(0.004, 0.0))
                  .ok());
  ASSERT_TRUE(s.setBasisPose(1, engine::BasisFrames::rig()).ok());
  EXPECT_TRUE(s.undo.isModified());
  test_support::TempDir dir;
  const std::uint64_t file = s.revisions().file;
  ASSERT_TRUE(engine::saveProjectSession(s, dir / "project.json").ok());
  EXPECT_FALSE(s.undo.isModified());
  EXPECT_GT(s.revisions().file, file);
  EXPECT_EQ(s.project.file, dir / "project.json");
  EXPECT_TRUE(fs::exists(dir / "masks/brow.png"));

  std::unique_ptr<ProjectSession> reopened;
  ASSERT_TRUE(engine::openProjectSession(dir / "project.json", reopened).ok());
  EXPECT_EQ(reopened->masks.region_names, s.masks.region_names);
  EXPECT_EQ(reopened->project.marker_uv, s.project.marker_uv);
  EXPECT_EQ(reopened->project.basis_shapes, s.project.basis_shapes);
  EXPECT_EQ(reopened->project.basis_neutral, s.project.basis_neutral);
  ASSERT_EQ(reopened->masks.image.data.size(), s.masks.image.data.size());
  float worst = 0.0f;
  for (size_t i = 0; i < s.masks.image.data.size(); ++i)
    worst = std::max(worst, std::abs(reopened->masks.image.data[i] - s.masks.image.data[i]));
  EXPECT_LT(worst, 1e-4f) << "16-bit PNGs, normalized again";
}

// Saved in place, a region writes the file of its name, never another region's: before, the mask paths went by slot,
// so a renamed region kept its old file name (after accepting suggested regions, brow_left sat in left_upper.png)
// and a reordered region wrote into the file of the region that had its slot before.
TEST_F(ProjectSessionTest, SavedInPlaceEachRegionWritesTheFileOfItsName) {
  test_support::TempDir dir;
  fs::copy(project_.parent_path(), dir / "copy", fs::copy_options::recursive);
  const fs::path project = dir / "copy" / "project.json", masks = dir / "copy" / "masks";
  const std::string left_upper_bytes = test_support::readText(masks / "left_upper.png");
  std::unique_ptr<ProjectSession> s;
  ASSERT_TRUE(engine::openProjectSession(project, s).ok());
  ASSERT_TRUE(s->renameRegion(0, "brow_left").ok());
  const std::vector<int> order = {0, 2, 1, 3}; // left_lower before right_upper
  ASSERT_TRUE(s->reorderRegions(order).ok());
  ASSERT_EQ(s->masks.region_names, (std::vector<std::string>{"brow_left", "left_lower", "right_upper", "right_lower"}));
  ASSERT_TRUE(engine::saveProjectSession(*s, project).ok());
  for (const engine::MaskSource& source : s->project.masks)
    EXPECT_EQ(source.path, masks / (source.region + ".png")) << source.region;
  // the renamed region's old file is left as it was (nothing is deleted), and no region writes into it
  EXPECT_EQ(test_support::readText(masks / "left_upper.png"), left_upper_bytes);
  std::unique_ptr<ProjectSession> reopened;
  ASSERT_TRUE(engine::openProjectSession(project, reopened).ok());
  EXPECT_EQ(reopened->masks.region_names, s->masks.region_names);
  ASSERT_EQ(reopened->masks.image.data.size(), s->masks.image.data.size());
  float worst = 0.0f;
  for (size_t i = 0; i < s->masks.image.data.size(); ++i)
    worst = std::max(worst, std::abs(reopened->masks.image.data[i] - s->masks.image.data[i]));
  EXPECT_LT(worst, 1e-4f) << "each region reads back its own mask";
}

// An unreadable region, renamed and saved in place, keeps naming its file (which it does not overwrite).
TEST_F(ProjectSessionTest, ARenamedUnreadableRegionKeepsItsFile) {
  test_support::TempDir dir;
  fs::copy(project_.parent_path(), dir / "copy", fs::copy_options::recursive);
  const fs::path project = dir / "copy" / "project.json", corrupt = dir / "copy" / "masks" / "left_upper.png";
  std::ofstream(corrupt, std::ios::binary | std::ios::trunc) << "not a png";
  std::unique_ptr<ProjectSession> s;
  ASSERT_TRUE(engine::openProjectSession(project, s).ok());
  ASSERT_TRUE(s->renameRegion(0, "brow").ok());
  ASSERT_TRUE(engine::saveProjectSession(*s, project).ok());
  EXPECT_EQ(s->project.masks[0].region, "brow");
  EXPECT_EQ(s->project.masks[0].path, corrupt);
  EXPECT_EQ(test_support::readText(corrupt), "not a png");
  EXPECT_FALSE(fs::exists(dir / "copy" / "masks" / "brow.png"));
  std::unique_ptr<ProjectSession> reopened;
  ASSERT_TRUE(engine::openProjectSession(project, reopened).ok());
  EXPECT_EQ(reopened->unreadable_masks, (std::vector<engine::KeptMaskFile>{{"brow", corrupt}}));
}

} // namespace
