// Finding the basis in a range-of-motion take (suggest-basis) and taking it from the rig: synthetic takes made from the
// sample rig whose holds are known, with an actor larger than the rig, per-shape amplitudes 0.7-1.3, head motion,
// noise and the shapes in shuffled order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/io/trc_writer.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/sample_project.h"
#include "engine/sample/synthetic_take.h"
#include "engine/solve/retarget.h"
#include "engine/suggest/take_basis_suggestion.h"
#include "sample_rom.h"
#include "temp_dir.h"

namespace {

using test_support::Hold;
using test_support::SampleRom;
using test_support::TempDir;

TEST(SuggestBasis, PutsEveryShapeInsideItsHold) {
  SampleRom rom;
  // the actor's face is 15% larger than the rig's, the basis neutral is the take's first (rest) frame
  const std::vector<Hold> holds = rom.writeRom("rom.trc", 11.5, 0.1, 11);
  rom.project.basis_neutral = {rom.dir / "rom.trc", 0, 0};
  rom.project.basis_shapes.clear();
  engine::TakeCache cache;
  engine::TakeBasisSuggestion suggestion;
  const engine::Status status =
      engine::suggestBasisFromTakes(rom.project, rom.rig, {rom.dir / "rom.trc"}, {}, cache, suggestion);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_NEAR(suggestion.rig_poses.transform.scale, 11.5, 0.05);
  ASSERT_EQ(suggestion.shapes.size(), static_cast<size_t>(rom.rig.shapeCount()));
  for (size_t s = 0; s < suggestion.shapes.size(); ++s) {
    const engine::ShapeSuggestion& shape = suggestion.shapes[s];
    const Hold& hold = holds[shape.shape];
    EXPECT_GE(shape.best.first, hold.first) << suggestion.shape_names[s];
    EXPECT_LE(shape.best.last, hold.last) << suggestion.shape_names[s];
    // (at least two frames: a hold, not a single frame; how far a hold reaches into the eased ramps' tops depends on
    // last-bit differences of the products, GCC's and clang's builds give noseWrinkle 3 and 2 frames here)
    EXPECT_GE(shape.best.last - shape.best.first + 1, 2) << suggestion.shape_names[s] << ": a hold, not a frame";
    EXPECT_TRUE(shape.confident) << suggestion.shape_names[s] << " score " << shape.best.score;
    EXPECT_TRUE(shape.overlaps.empty()) << suggestion.shape_names[s];
    EXPECT_GT(shape.best.amplitude, 0.6) << suggestion.shape_names[s];
    EXPECT_LT(shape.best.amplitude, 1.4) << suggestion.shape_names[s];
  }
}

TEST(SuggestBasis, EachShapeTakesTheBestTakeAndWritingKeepsTheProjectReadable) {
  SampleRom rom;
  const std::vector<Hold> first = rom.writeRom("first.trc", 10.0, 0.1, 5);
  const std::vector<Hold> second = rom.writeRom("second.trc", 10.0, 0.1, 6);
  rom.project.basis_neutral = {rom.dir / "first.trc", 0, 0};
  rom.project.basis_shapes.clear();
  engine::TakeCache cache;
  engine::TakeBasisSuggestion suggestion;
  const engine::Status status = engine::suggestBasisFromTakes(
      rom.project, rom.rig, {rom.dir / "first.trc", rom.dir / "second.trc"}, {}, cache, suggestion);
  ASSERT_TRUE(status.ok()) << status.text();
  ASSERT_EQ(suggestion.takes.size(), 2u);
  for (const auto& shape : suggestion.shapes) {
    const Hold& hold = (shape.best.take == 0 ? first : second)[shape.shape];
    EXPECT_GE(shape.best.first, hold.first);
    EXPECT_LE(shape.best.last, hold.last);
  }
  const auto written = engine::applyBasisSuggestion(suggestion, rom.project);
  EXPECT_EQ(written.size(), suggestion.shapes.size());
  EXPECT_TRUE(rom.project.shapesWithoutPose().empty());
  ASSERT_TRUE(engine::writeProject(rom.dir / "project.json", rom.project).ok());
  engine::Project again;
  ASSERT_TRUE(engine::readProject(rom.dir / "project.json", again).ok());
  EXPECT_EQ(again.basis_shapes, rom.project.basis_shapes);
}

TEST(SuggestBasis, OnlyTheListedShapesAndAnUnknownOneIsAnError) {
  SampleRom rom;
  rom.writeRom("rom.trc", 10.0, 0.1, 2);
  rom.project.basis_neutral = {rom.dir / "rom.trc", 0, 0};
  engine::TakeCache cache;
  engine::TakeBasisSuggestion suggestion;
  const std::string a = rom.rig.shapes[3].name, b = rom.rig.shapes[1].name;
  const engine::Status status =
      engine::suggestBasisFromTakes(rom.project, rom.rig, {rom.dir / "rom.trc"}, {a, b}, cache, suggestion);
  ASSERT_TRUE(status.ok()) << status.text();
  EXPECT_EQ(suggestion.shape_names, (std::vector<std::string>{b, a})); // rig order
  const engine::Status unknown =
      engine::suggestBasisFromTakes(rom.project, rom.rig, {rom.dir / "rom.trc"}, {"wink"}, cache, suggestion);
  EXPECT_EQ(unknown.message, "\"wink\" is not a rig shape");
}

TEST(SuggestBasis, RestAndRampsAreNotHolds) {
  // one marker, one shape moving it along +x: a ramp to 2 mm, a short spike to 3 mm, then a hold at 2.5 mm
  const int frames = 200;
  Eigen::MatrixXd displacement = Eigen::MatrixXd::Zero(3, frames);
  for (int f = 20; f < 60; ++f)
    displacement(0, f) = 2.0 * (f - 20) / 40.0;
  for (int f = 60; f < 63; ++f)
    displacement(0, f) = 3.0;
  for (int f = 100; f < 140; ++f)
    displacement(0, f) = 2.5;
  Eigen::MatrixXd predicted(3, 1);
  predicted << 1.0, 0.0, 0.0;
  engine::BasisSuggestionOptions options;
  const auto found = engine::suggestBasis(displacement, predicted, {0}, options);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_GE(found[0].best.first, 100);
  EXPECT_LE(found[0].best.last, 139);
  EXPECT_NEAR(found[0].best.amplitude, 2.5, 1e-12);
  EXPECT_NEAR(found[0].best.score, 1.0, 1e-12);
  ASSERT_FALSE(found[0].runner_ups.empty());
  // the ramp's top and the spike are runner-ups at best
  for (const auto& r : found[0].runner_ups)
    EXPECT_LT(r.last, 100);

  // a shape the take never performs (it moves along y): no confident match
  predicted << 0.0, 1.0, 0.0;
  EXPECT_FALSE(engine::suggestBasis(displacement, predicted, {0}, options)[0].best.valid());
}

TEST(RigBasis, SameIdentityRetargetsLikeTheCapturedPoses) {
  SampleRom rom;
  engine::TakeCache cache;
  engine::RetargetSetup captured, from_rig;
  // the global solve: a localized region leaves the shapes its markers do not see free, so its weights are not unique
  engine::RetargetOverrides global;
  global.mode = engine::SolveMode::global;
  ASSERT_TRUE(engine::prepareRetarget(rom.project, global, cache, captured).ok());
  engine::Project rig_project = rom.project;
  for (auto& [name, frames] : rig_project.basis_shapes)
    frames = engine::BasisFrames::rig();
  ASSERT_TRUE(engine::prepareRetarget(rig_project, global, cache, from_rig).ok());
  // the rig poses reproduce the captured training poses to within the training take's noise
  EXPECT_LT((captured.S - from_rig.S).cwiseAbs().maxCoeff(), 0.5);

  // a performance of known weights (two shapes at a time, 0.1-0.4 each), head motion and noise
  const int frames = 120, shapes = rom.rig.shapeCount();
  Eigen::MatrixXd truth = Eigen::MatrixXd::Zero(shapes, frames);
  std::mt19937 random(4);
  std::uniform_real_distribution<double> weight(0.1, 0.4);
  for (int f = 0; f < frames; ++f)
    truth(f % shapes, f) = weight(random), truth((f * 7 + 3) % shapes, f) += weight(random);
  std::vector<engine::Mesh::RowsX3f> deltas;
  for (const auto& shape : rom.rig.shapes)
    deltas.push_back(shape.delta);
  engine::SyntheticTakeSpec spec;
  spec.noise_mm = 0.05;
  spec.head_motion = engine::wobblingHeadMotion(frames, spec.rate, Eigen::Vector3d(0, -80, -20), 6.0, 15.0);
  const engine::Take take = engine::synthesizeTake(rom.rig.neutral.V, deltas, truth, rom.markers, spec);
  auto solve = [&](const engine::RetargetSetup& setup, engine::RetargetSummary& summary) {
    Eigen::MatrixXd all(setup.shapeCount(), frames);
    EXPECT_TRUE(engine::retargetTake(
                    setup, take, "performance",
                    [&](int first, const Eigen::MatrixXd& W) {
                      all.middleCols(first, W.cols()) = W;
                      return std::string();
                    },
                    &summary)
                    .ok());
    return all;
  };
  engine::RetargetSummary a, b;
  const Eigen::MatrixXd Wa = solve(captured, a), Wb = solve(from_rig, b);
  // as accurate as the captured poses: the weight error against the truth (small shapes such as noseWrinkle move the
  // markers by about 2 mm, so noise shows in their weights either way) and the marker fit
  const double captured_error = std::sqrt((Wa - truth).squaredNorm() / static_cast<double>(truth.size()));
  const double rig_error = std::sqrt((Wb - truth).squaredNorm() / static_cast<double>(truth.size()));
  EXPECT_LT(captured_error, 0.08);
  EXPECT_LT(rig_error, 1.2 * captured_error + 0.005) << "captured " << captured_error;
  EXPECT_LT(b.mean_fit_rms, a.mean_fit_rms + 0.05);
  EXPECT_EQ(b.head_rms.size(), static_cast<size_t>(frames));
}

TEST(RigBasis, ProjectsMayMixCapturedAndRigPosesAndTheFileSaysRig) {
  SampleRom rom;
  const std::string first = rom.rig.shapes[0].name;
  rom.project.basis_shapes[first] = engine::BasisFrames::rig();
  ASSERT_TRUE(engine::writeProject(rom.dir / "mixed.json", rom.project).ok());
  EXPECT_NE(rom.project.document.find("\"" + first + "\": \"rig\""), std::string::npos);
  engine::Project mixed;
  ASSERT_TRUE(engine::readProject(rom.dir / "mixed.json", mixed).ok());
  EXPECT_TRUE(mixed.basis_shapes.at(first).from_rig);
  EXPECT_FALSE(mixed.basis_shapes.at(rom.rig.shapes[1].name).from_rig);
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  EXPECT_TRUE(engine::prepareRetarget(mixed, {}, cache, setup).ok());

  // every shape from the rig is written as "shapes": "rig"
  for (auto& [name, frames] : mixed.basis_shapes)
    frames = engine::BasisFrames::rig();
  ASSERT_TRUE(engine::writeProject(rom.dir / "rig.json", mixed).ok());
  EXPECT_NE(mixed.document.find("\"shapes\": \"rig\""), std::string::npos);

  // a rig pose needs the markers' UVs
  mixed.marker_uv.clear();
  const engine::Status no_uv = engine::prepareRetarget(mixed, {}, cache, setup);
  EXPECT_NE(no_uv.message.find("has none (run `mocapblend place-markers` first)"), std::string::npos) << no_uv.message;
}

} // namespace
