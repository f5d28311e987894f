// Region influence and scale-free regularization on the bundled sample (16 shapes, four quadrant masks): a shape
// that acts only in the lower face is not solved (weight 0) and not exported in the upper regions; min_influence 0
// gives the weights of a solve without influence bit for bit; takes in cm give the weights of takes in mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "engine/export/gltf_writer.h"
#include "engine/io/take_io.h"
#include "engine/mask/region_influence.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/frame_targets.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "temp_dir.h"

namespace {

using test_support::TempDir;

struct SampleFixture {
  TempDir dir;
  engine::Project project;
  engine::TakeCache cache;

  SampleFixture() {
    EXPECT_TRUE(engine::writeSampleProject(dir / "sample").ok());
    EXPECT_TRUE(engine::readProject(dir / "sample/project.json", project).ok());
  }
  int shape(const std::string& name) const {
    for (size_t i = 0; i < project.rig.shapes.size(); ++i)
      if (project.rig.shapes[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int region(const std::string& name) const {
    for (size_t k = 0; k < project.masks.size(); ++k)
      if (project.masks[k].region == name) return static_cast<int>(k);
    return -1;
  }
  engine::TakeWeights solve(const engine::RetargetOverrides& overrides, engine::RetargetSetup* setup_out = nullptr) {
    engine::RetargetSetup setup;
    EXPECT_TRUE(engine::prepareRetarget(project, overrides, cache, setup).ok());
    engine::Status status;
    const engine::Take* take = cache.get(project.takes.front(), status);
    EXPECT_NE(take, nullptr) << status.text();
    engine::TakeWeights weights;
    EXPECT_TRUE(engine::solveTakeWeights(setup, project, *take, project.takes.front().string(), weights).ok());
    if (setup_out) *setup_out = setup;
    return weights;
  }
};

TEST(RegionInfluence, AShapeOfTheLowerFaceIsNotSolvedInTheUpperRegions) {
  SampleFixture f;
  engine::RetargetSetup setup;
  const engine::TakeWeights weights = f.solve({}, &setup);
  const int frown = f.shape("mouthFrown"), brow = f.shape("browRaise");
  const int upper = f.region("left_upper"), lower = f.region("left_lower");
  ASSERT_GE(frown, 0);
  ASSERT_GE(upper, 0);
  // the frown moves the lower face only: none of its deformation is under the upper masks
  ASSERT_EQ(setup.influence.rows(), 4);
  EXPECT_LT(setup.influence(upper, frown), 0.01);
  EXPECT_GT(setup.influence(lower, frown), 0.4);
  EXPECT_GT(setup.influence(upper, brow), 0.4);
  // a normalized mask set shares every shape's deformation out completely
  for (int i = 0; i < setup.shapeCount(); ++i)
    EXPECT_NEAR(setup.influence.col(i).sum(), 1.0, 1e-4) << i;
  EXPECT_FALSE(setup.solves(upper, frown));
  EXPECT_TRUE(setup.solves(lower, frown));
  EXPECT_TRUE(setup.solves(upper, brow));
  // its weight there is 0 in every frame, while the lower region uses it
  EXPECT_EQ(weights.W.row(upper * weights.shapeCount() + frown).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(weights.W.row(lower * weights.shapeCount() + frown).maxCoeff(), 0.1);

  // not exported for that region: the glTF has no such target (and says how many it left out)
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(f.project, engine::SolveMode::localized, rig).ok());
  EXPECT_FALSE(rig.solves(upper, frown));
  engine::GltfExportInfo info;
  ASSERT_TRUE(engine::writeGltf(f.dir / "w.glb", rig, weights, {}, &info).ok());
  int unsolved = 0;
  for (int k = 0; k < weights.regionCount(); ++k)
    for (int i = 0; i < weights.shapeCount(); ++i)
      unsolved += weights.solves(k, i) ? 0 : 1;
  EXPECT_GT(unsolved, 0);
  EXPECT_EQ(info.unsolved_targets + info.zero_targets + info.targets, weights.regionCount() * weights.shapeCount());
  EXPECT_GE(info.unsolved_targets, unsolved - info.zero_targets);
}

TEST(RegionInfluence, MinInfluenceZeroSolvesEveryShapeAsBefore) {
  SampleFixture f;
  engine::RetargetOverrides every_shape;
  every_shape.min_influence = 0.0;
  engine::RetargetSetup setup;
  const engine::TakeWeights weights = f.solve(every_shape, &setup);
  EXPECT_EQ(setup.solved.size(), 0) << "no shape mask: every shape everywhere, as before region influence";
  // the plain per-frame solve without any shape mask (the solver as it was before region influence; the solver's own
  // test shows that a mask allowing every shape is bit for bit the same as none). FrameTargets keeps the stabilized
  // targets in float, so this comparison allows their rounding.
  solver::BlendSolver plain;
  ASSERT_EQ(plain.setup(setup.S, setup.A, setup.settings), "");
  engine::Status status;
  const engine::Take* take = f.cache.get(f.project.takes.front(), status);
  engine::FrameTargets targets;
  ASSERT_TRUE(engine::frameTargets(setup, *take, "take", targets).ok());
  Eigen::VectorXd t;
  std::vector<std::uint8_t> present;
  Eigen::MatrixXd W(setup.shapeCount(), setup.regionCount());
  for (int frame = 0; frame < targets.frameCount(); ++frame) {
    ASSERT_TRUE(targets.frame(frame, t, present));
    ASSERT_EQ(plain.solveFrame(t, present.data(), W, nullptr), solver::SolveError::none);
    for (int k = 0; k < setup.regionCount(); ++k)
      ASSERT_LE(
          (weights.W.col(frame).segment(k * setup.shapeCount(), setup.shapeCount()) - W.col(k)).cwiseAbs().maxCoeff(),
          1e-5)
          << "frame " << frame << " region " << k;
  }
  // and the default threshold changes them (the test can tell the two apart)
  EXPECT_GT((f.solve({}).W - weights.W).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(RegionInfluence, ARegionsOwnListsOverrideTheThreshold) {
  SampleFixture f;
  const int upper = f.region("left_upper"), frown = f.shape("mouthFrown"), brow = f.shape("browRaise");
  f.project.masks[static_cast<size_t>(upper)].include_shapes = {"mouthFrown"};
  f.project.masks[static_cast<size_t>(upper)].exclude_shapes = {"browRaise"};
  engine::RetargetSetup setup;
  f.solve({}, &setup);
  EXPECT_TRUE(setup.solves(upper, frown));
  EXPECT_FALSE(setup.solves(upper, brow));
  // a name that is not a rig shape is an error naming the entry
  f.project.masks[static_cast<size_t>(upper)].exclude_shapes = {"browRaise", "noSuchShape"};
  engine::RetargetSetup bad;
  const engine::Status s = engine::prepareRetarget(f.project, {}, f.cache, bad);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message.find("masks[0] (\"left_upper\").exclude: \"noSuchShape\" is not a shape of the rig"),
            std::string::npos)
      << s.message;
}

TEST(RegionInfluence, TheListsAndTheThresholdSurviveASave) {
  SampleFixture f;
  f.project.masks[0].include_shapes = {"mouthFrown"};
  f.project.min_influence = 0.1;
  ASSERT_TRUE(engine::writeProject(f.dir / "sample/project.json", f.project).ok());
  engine::Project again;
  ASSERT_TRUE(engine::readProject(f.dir / "sample/project.json", again).ok());
  EXPECT_EQ(again.masks[0].include_shapes, std::vector<std::string>{"mouthFrown"});
  EXPECT_TRUE(again.masks[0].exclude_shapes.empty());
  EXPECT_EQ(again.min_influence, 0.1);
  EXPECT_EQ(again.solver.regularization, solver::Regularization::relative);
}

// The same project with its takes in cm instead of mm (every coordinate / 10): the same damping and smoothing give
// the same weights, because relative regularization scales with each region's data term.
TEST(ScaleFreeRegularization, TakesInCmGiveTheWeightsOfTakesInMm) {
  SampleFixture f;
  engine::RetargetOverrides overrides;
  overrides.damping = 0.02;
  overrides.smoothing = 0.5;
  const engine::TakeWeights mm = f.solve(overrides);
  // every take the project names (the basis's training take and the performance), scaled
  engine::Project cm = f.project;
  std::map<std::filesystem::path, std::filesystem::path> scaled;
  const auto scale = [&](const std::filesystem::path& path) {
    if (path.empty()) return path;
    if (!scaled.count(path)) {
      engine::Take take;
      EXPECT_TRUE(engine::readTake(path, take).ok());
      take.positions *= 0.1f;
      const auto out = f.dir / ("cm_" + path.filename().string());
      EXPECT_TRUE(engine::writeTake(out, take).ok());
      scaled[path] = out;
    }
    return scaled[path];
  };
  cm.basis_neutral.take = scale(cm.basis_neutral.take);
  for (auto& [name, frames] : cm.basis_shapes)
    frames.take = scale(frames.take);
  for (auto& take : cm.takes)
    take = scale(take);
  SampleFixture g;
  g.project = cm;
  const engine::TakeWeights in_cm = g.solve(overrides);
  EXPECT_LE((mm.W - in_cm.W).cwiseAbs().maxCoeff(), 1e-4);
  // the residual is in the takes' unit: a tenth
  EXPECT_NEAR(in_cm.summary.mean_fit_rms, 0.1 * mm.summary.mean_fit_rms, 1e-3 * mm.summary.mean_fit_rms + 1e-9);
  // the absolute convention has no such property
  overrides.regularization = solver::Regularization::absolute;
  overrides.damping = 50.0;
  EXPECT_GT((f.solve(overrides).W - g.solve(overrides).W).cwiseAbs().maxCoeff(), 0.01);
}

// A project written before regularization had a scale: its numbers keep their meaning (absolute), nothing changes
// silently; new projects say "relative".
TEST(ScaleFreeRegularization, AFileWithoutTheKeyKeepsAbsoluteNumbers) {
  SampleFixture f;
  const auto file = f.dir / "sample/project.json";
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"regularization\": \"relative\""), std::string::npos);
  const auto at = text.find("\"regularization\": \"relative\",");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, std::string("\"regularization\": \"relative\",").size());
  std::ofstream(file) << text;
  engine::Project old;
  ASSERT_TRUE(engine::readProject(file, old).ok());
  EXPECT_EQ(old.solver.regularization, solver::Regularization::absolute);
  EXPECT_EQ(old.solver.smoothing, f.project.solver.smoothing); // the number as written
}

} // namespace
