// export-rig on the bundled sample: the targets are the region-split shapes (read back exactly), zero ones are
// skipped, and the names are those of the .anim curves.
#include <gtest/gtest.h>

#include "engine/export/region_rig_obj_export.h"
#include "engine/io/obj_mesh_reader.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/region_rig.h"
#include "temp_dir.h"

namespace {

using test_support::TempDir;

struct Sample {
  TempDir dir;
  engine::Project project;
  Sample() {
    engine::SampleProjectSummary summary;
    EXPECT_TRUE(engine::writeSampleProject(dir / "sample", &summary).ok());
    EXPECT_TRUE(engine::readProject(summary.project, project).ok());
  }
};

TEST(ExportRig, WritesTheNeutralAndEveryNonZeroRegionSplitShapeExactly) {
  Sample s;
  s.project.min_influence = 0.0; // every pair is solved, so the targets of a shape sum to it
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::localized, rig).ok());
  std::vector<engine::RegionShapeTarget> written;
  const auto out = s.dir / "rig out";
  ASSERT_TRUE(engine::exportRegionRigObj(rig, false, out, &written).ok());
  // the sample's quadrant masks are soft but each leaves part of the face at exactly 0; every shape moves somewhere
  // in each region, so every pair is kept only if its delta overlaps the region
  EXPECT_EQ(written.size(), engine::nonZeroRegionShapeTargets(rig, false).size());
  EXPECT_GT(written.size(), 0u);
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().extension(), ".obj") << entry.path(); // no staging folder or temporary left
    ++files;
  }
  EXPECT_EQ(files, written.size() + 1);

  engine::Mesh neutral;
  ASSERT_TRUE(engine::readObjMesh(out / "neutral.obj", neutral).ok());
  EXPECT_EQ(neutral.V, rig.rig.neutral.V);
  EXPECT_EQ(neutral.UV, rig.rig.neutral.UV);
  // sum over regions of each shape's targets gives the shape back (the regions' weights sum to 1)
  std::vector<engine::Mesh::RowsX3f> sums(static_cast<size_t>(rig.rig.shapeCount()),
                                          engine::Mesh::RowsX3f::Zero(rig.rig.vertexCount(), 3));
  for (const auto& t : written) {
    EXPECT_EQ(t.name, rig.rig.shapes[static_cast<size_t>(t.shape)].name + "_" +
                          rig.region_names[static_cast<size_t>(t.region)]);
    engine::Mesh target;
    ASSERT_TRUE(engine::readObjMesh(out / (t.name + ".obj"), target).ok()) << t.name;
    EXPECT_EQ(target.F, neutral.F);
    EXPECT_EQ(target.FUV, neutral.FUV);
    EXPECT_EQ(target.UV, neutral.UV);
    const engine::Mesh::RowsX3f expected = rig.rig.neutral.V + engine::regionShapeDelta(rig, t.region, t.shape);
    EXPECT_EQ(target.V, expected) << t.name; // %.9g round-trips every float
    sums[static_cast<size_t>(t.shape)] += target.V - rig.rig.neutral.V;
  }
  for (int i = 0; i < rig.rig.shapeCount(); ++i)
    EXPECT_LT((sums[static_cast<size_t>(i)] - rig.rig.shapes[static_cast<size_t>(i)].delta).cwiseAbs().maxCoeff(),
              1e-5f)
        << rig.rig.shapes[static_cast<size_t>(i)].name;
}

TEST(ExportRig, LeavesOutThePairsARegionDoesNotSolve) {
  Sample s;
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::localized, rig).ok());
  std::vector<engine::RegionShapeTarget> written;
  ASSERT_TRUE(engine::exportRegionRigObj(rig, false, s.dir / "rig out", &written).ok());
  size_t unsolved_nonzero = 0;
  for (const auto& t : engine::nonZeroRegionShapeTargets(rig, false))
    unsolved_nonzero += rig.solves(t.region, t.shape) ? 0 : 1;
  EXPECT_GT(unsolved_nonzero, 0u) << "the sample's quadrants leave some shapes out of some regions";
  EXPECT_EQ(written.size() + unsolved_nonzero, engine::nonZeroRegionShapeTargets(rig, false).size());
  for (const auto& t : written) {
    EXPECT_TRUE(rig.solves(t.region, t.shape)) << t.name;
    EXPECT_NE(t.name, "jawOpen_left_upper");
  }
}

TEST(ExportRig, SkipsZeroTargetsAndNamesGlobalShapesPlainly) {
  Sample s;
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::localized, rig).ok());
  // a region that covers no vertex at all: none of its pairs is a target, and the others keep their names
  rig.region_names.push_back("empty");
  rig.region_weights.conservativeResize(Eigen::NoChange, rig.regionCount());
  rig.region_weights.col(rig.regionCount() - 1).setZero();
  const auto all = engine::nonZeroRegionShapeTargets(rig, false);
  for (const auto& t : all)
    EXPECT_NE(t.region, rig.regionCount() - 1) << t.name;

  engine::RegionRig global;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::global, global).ok());
  std::vector<engine::RegionShapeTarget> written;
  ASSERT_TRUE(engine::exportRegionRigObj(global, true, s.dir / "global", &written).ok());
  ASSERT_EQ(static_cast<int>(written.size()), global.rig.shapeCount());
  for (int i = 0; i < global.rig.shapeCount(); ++i) {
    EXPECT_EQ(written[static_cast<size_t>(i)].name, global.rig.shapes[static_cast<size_t>(i)].name);
    EXPECT_TRUE(std::filesystem::exists(s.dir / "global" / (global.rig.shapes[static_cast<size_t>(i)].name + ".obj")));
  }
}

TEST(ExportRig, AFolderThatCannotBeMadeIsAnError) {
  Sample s;
  engine::RegionRig rig;
  ASSERT_TRUE(engine::loadRegionRig(s.project, engine::SolveMode::global, rig).ok());
  const auto file = s.dir.write("not a folder", "x");
  const engine::Status status = engine::exportRegionRigObj(rig, true, file);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(status.file, file.string());
  EXPECT_EQ(status.message, "is not a folder");
  EXPECT_EQ(test_support::readText(file), "x");
}

} // namespace
