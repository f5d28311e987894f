// Basis diagnostics (near-duplicate poses, shared frames, unobserved shapes) and the head-marker fit figures.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/project/project.h"
#include "engine/solve/head_fit.h"
#include "engine/suggest/basis_diagnostics.h"
#include "engine/suggest/marker_surface_points.h"
#include "temp_dir.h"

namespace {

// Four markers: q0, q1 weighted by region 0 (left), q2, q3 by region 1 (right).
//   shape a moves q0 and q2 up; shape b moves q0 up and q2 sideways; shape c moves only q3.
struct FourMarkers {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(12, 4);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 2);
  FourMarkers() {
    S(3 * 0 + 1, 1) = 2.0, S(3 * 2 + 1, 1) = 2.0; // a
    S(3 * 0 + 1, 2) = 2.0, S(3 * 2 + 0, 2) = 2.0; // b
    S(3 * 3 + 2, 3) = 2.0;                        // c
    A << 1, 0, 1, 0, 0, 1, 0, 1;
  }
};

TEST(BasisDiagnostics, APairAlikeInOneRegionOnlyIsNamedWithTheRegion) {
  FourMarkers m;
  const auto d = engine::basisDiagnostics(m.S, m.A, {});
  ASSERT_EQ(d.near_duplicates.size(), 1u);
  EXPECT_EQ(d.near_duplicates[0].a, 0);
  EXPECT_EQ(d.near_duplicates[0].b, 1);
  EXPECT_EQ(d.near_duplicates[0].region, 0);
  EXPECT_NEAR(d.near_duplicates[0].cosine, 1.0, 1e-12);
  // region 0 does not see c; region 1 sees all three
  ASSERT_EQ(d.regions.size(), 2u);
  EXPECT_EQ(d.regions[0].unobserved, std::vector<int>{2});
  EXPECT_TRUE(d.regions[1].unobserved.empty());
  EXPECT_EQ(d.regions[0].weighted_markers, 2);
  const auto warnings = engine::basisWarnings(d, {"a", "b", "c"}, {"left", "right"});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("in region \"left\" the poses of \"a\" and \"b\""), std::string::npos) << warnings[0];
  const auto layout = engine::observationReport(d, {"a", "b", "c"}, {"left", "right"});
  ASSERT_EQ(layout.size(), 1u);
  EXPECT_NE(layout[0].find("region \"left\" (2 weighted markers) barely observes 1 of 3 shapes"), std::string::npos)
      << layout[0];
}

TEST(BasisDiagnostics, TheSplitRigTrapIsNamed) {
  // eyeBlink_L and eyeBlink_R given the same symmetric frame: identical poses everywhere
  FourMarkers m;
  m.S.col(2) = m.S.col(1);
  const engine::BasisFrames frame{"/takes/training.c3d", 40, 40, false};
  const auto d = engine::basisDiagnostics(m.S, m.A, {frame, frame, {"/takes/training.c3d", 41, 41, false}});
  ASSERT_EQ(d.same_frames.size(), 1u);
  EXPECT_EQ(d.same_frames[0], (std::pair<int, int>{0, 1}));
  ASSERT_EQ(d.near_duplicates.size(), 1u); // over all markers; not repeated per region
  EXPECT_EQ(d.near_duplicates[0].region, -1);
  const auto warnings = engine::basisWarnings(d, {"eyeBlink_L", "eyeBlink_R", "c"}, {"left", "right"});
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "basis: shapes \"eyeBlink_L\" and \"eyeBlink_R\" use the same frames (training.c3d frame 40): "
                         "give each the frames where the actor holds it");
  EXPECT_NE(warnings[1].find("near-duplicates (cosine 1.000 over all face markers)"), std::string::npos);
}

TEST(HeadFit, StatsNameTheFramesOverTheThreshold) {
  const float nan = std::nanf("");
  const std::vector<float> rms = {0.5f, 0.7f, 2.5f, 3.0f, 0.6f, nan, 2.2f, 0.4f};
  const auto stats = engine::headFitStats(rms, 2.0);
  EXPECT_EQ(stats.aligned_frames, 7);
  EXPECT_FLOAT_EQ(stats.median_mm, 0.7f);
  EXPECT_FLOAT_EQ(stats.max_mm, 3.0f);
  EXPECT_EQ(stats.max_frame, 3);
  EXPECT_EQ(stats.over_frames, 3);
  EXPECT_EQ(stats.over_runs, (std::vector<std::pair<int, int>>{{2, 3}, {6, 6}}));
  EXPECT_EQ(engine::frameRunsText(stats.over_runs), "frames 2-3, 6");
  const auto warnings = engine::headFitWarnings(stats, {}, {});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("3 frames over 2.00 mm (frames 2-3, 6)"), std::string::npos) << warnings[0];
}

TEST(HeadFit, ASlidingHeadMarkerIsNamedAndSeveralAreSummed) {
  // four head markers on a rigid square; H2 slides 5 mm up and back over the take
  engine::Take take;
  take.labels = {"H0", "H1", "H2", "H3"};
  take.rate = 60;
  const int frames = 100;
  take.positions.resize(12, frames);
  for (int f = 0; f < frames; ++f) {
    const float slide = 5.0f * std::sin(3.14159f * f / (frames - 1));
    take.positions.col(f) << 0, 0, 0, 50, 0, 0, 0, 50 + slide, 0, 50, 50, 0;
  }
  engine::TakeBinding binding;
  binding.head = {0, 1, 2, 3};
  const auto change = engine::headMarkerDistanceChange(take, binding);
  ASSERT_EQ(change.size(), 4u);
  EXPECT_GT(change[2], 3.0);
  for (int h : {0, 1, 3})
    EXPECT_LT(change[h], 2.0) << h;
  const auto warnings = engine::headFitWarnings(engine::headFitStats({}), change, take.labels);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("head marker \"H2\" is not rigid"), std::string::npos) << warnings[0];
  // most of them sliding: one line, not "leave them all out"
  const auto all = engine::headFitWarnings(engine::headFitStats({}), {3.0, 2.5, 4.0, 1.0}, take.labels);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NE(all[0].find("the head markers are not rigid"), std::string::npos) << all[0];
}

TEST(MarkerSurfacePoints, AUvInsideATriangleGivesItsBarycentricPoint) {
  // two triangles of a unit square in UV, lifted to a tilted plane in 3D
  engine::Mesh mesh;
  mesh.V.resize(4, 3);
  mesh.V << 0, 0, 0, 2, 0, 1, 2, 2, 1, 0, 2, 0;
  mesh.UV.resize(4, 2);
  mesh.UV << 0, 0, 1, 0, 1, 1, 0, 1;
  mesh.F.resize(2, 3);
  mesh.F << 0, 1, 2, 0, 2, 3;
  mesh.FUV = mesh.F;
  std::vector<engine::MarkerSurfacePoint> points;
  ASSERT_TRUE(engine::markerSurfacePoints(mesh, {}, {{0.75, 0.25}, {0.25, 0.5}, {1.2, 0.5}}, points).ok());
  const Eigen::Matrix3Xd at = engine::atSurfacePoints(mesh.V, mesh, points);
  EXPECT_EQ(points[0].face, 0);
  EXPECT_TRUE(at.col(0).isApprox(Eigen::Vector3d(1.5, 0.5, 0.75)));
  EXPECT_EQ(points[1].face, 1);
  EXPECT_TRUE(at.col(1).isApprox(Eigen::Vector3d(0.5, 1.0, 0.25)));
  // outside the layout: the closest edge point, and how far the UV was
  EXPECT_NEAR(points[2].uv_gap, 0.2, 1e-12);
  EXPECT_TRUE(at.col(2).isApprox(Eigen::Vector3d(2.0, 1.0, 1.0)));
  // no paintable triangle
  EXPECT_FALSE(engine::markerSurfacePoints(mesh, {false, false}, {{0.5, 0.5}}, points).ok());
}

} // namespace
