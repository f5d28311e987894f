// Stabilization and retargeting with known ground truth, in memory: the sample head's shapes, markers glued to its
// vertices, a take driven by one-sided half shapes and a moving head.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/sample/sample_head.h"
#include "engine/sample/synthetic_take.h"
#include "engine/solve/head_stabilizer.h"
#include "engine/solve/retarget.h"

namespace {

// The sample head, its markers and a solver set-up built directly (no files).
struct Fixture {
  engine::SampleHead head = engine::makeSampleHead();
  std::vector<engine::SyntheticMarker> face, headm;
  std::vector<Eigen::Vector2f> face_uv;

  Fixture() {
    // face markers at M_Face vertices nearest to a grid over the face, away from the midline
    int id = 0;
    for (float v = 0.35f; v <= 0.80f; v += 0.05f)
      for (float u : {0.36f, 0.40f, 0.44f, 0.47f, 0.53f, 0.56f, 0.60f, 0.64f})
        face.push_back({"F" + std::to_string(id++), nearestSkinVertex(u, v)});
    // head markers on the crown and the back of the head, which no shape moves
    headm = {{"H1", nearestSkinVertex(0.5f, 0.98f)},
             {"H2", nearestSkinVertex(0.05f, 0.8f)},
             {"H3", nearestSkinVertex(0.25f, 0.9f)},
             {"H4", nearestSkinVertex(0.75f, 0.9f)}};
  }
  int nearestSkinVertex(float u, float v) {
    const engine::Mesh& m = head.neutral;
    int best = -1;
    float best_d = 1e9f;
    for (int f = 0; f < m.faceCount(); ++f) {
      if (m.face_material[f] != 0) continue;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector2f uv = m.UV.row(m.FUV(f, c)).transpose();
        const float d = (uv - Eigen::Vector2f(u, v)).squaredNorm();
        if (d < best_d) best_d = d, best = m.F(f, c);
      }
    }
    face_uv.push_back(Eigen::Vector2f(u, v));
    return best;
  }
  std::vector<engine::SyntheticMarker> allMarkers() const {
    auto all = face;
    all.insert(all.end(), headm.begin(), headm.end());
    return all;
  }
  engine::Mesh::RowsX3f delta(const engine::Mesh::RowsX3f& shape) const { return shape - head.neutral.V; }
};

TEST(HeadStabilizer, RemovesAKnownRigidMotion) {
  Fixture fx;
  const int frames = 50;
  engine::SyntheticTakeSpec spec;
  spec.head_motion = engine::wobblingHeadMotion(frames, 60.0, Eigen::Vector3d(0, 0, 0), 12.0, 30.0);
  const Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(1, frames);
  const std::vector<engine::Mesh::RowsX3f> deltas{fx.delta(fx.head.shapes[0])};
  const engine::Take moving = engine::synthesizeTake(fx.head.neutral.V, deltas, weights, fx.allMarkers(), spec);
  spec.head_motion.clear();
  const engine::Take still = engine::synthesizeTake(fx.head.neutral.V, deltas, weights, fx.allMarkers(), spec);

  std::vector<std::string> face_names, head_names;
  for (auto& m : fx.face)
    face_names.push_back(m.label);
  for (auto& m : fx.headm)
    head_names.push_back(m.label);
  engine::TakeBinding binding;
  ASSERT_TRUE(engine::bindTake(moving, "moving", face_names, head_names, binding).ok());
  Eigen::Matrix3Xd reference(3, 4);
  for (int h = 0; h < 4; ++h)
    reference.col(h) = still.position(0, binding.head[h]).cast<double>();
  const engine::HeadStabilizer stabilizer(reference);
  Eigen::VectorXd t(3 * face_names.size());
  std::vector<std::uint8_t> present(face_names.size());
  for (int f = 0; f < frames; ++f) {
    ASSERT_EQ(stabilizer.stabilize(moving, binding, f, t, present.data()), engine::StabilizeResult::ok);
    for (size_t q = 0; q < face_names.size(); ++q)
      EXPECT_LE((t.segment<3>(3 * q) - still.position(f, binding.face[q]).cast<double>()).norm(), 1e-3)
          << "frame " << f; // float storage: ~1e-4 mm
  }
  // two head markers missing: too few to stabilize
  engine::Take occluded = moving;
  occluded.positions.block<3, 1>(3 * binding.head[0], 5).setConstant(engine::Take::kMissing);
  occluded.positions.block<3, 1>(3 * binding.head[2], 5).setConstant(engine::Take::kMissing);
  int visible = -1;
  EXPECT_EQ(stabilizer.stabilize(occluded, binding, 5, t, present.data(), &visible),
            engine::StabilizeResult::too_few_head);
  EXPECT_EQ(visible, 2);
}

TEST(BindTake, MissingMarkerAndSubjectPrefix) {
  engine::Take take;
  take.labels = {"Actor:F01", "F02"};
  take.positions = Eigen::MatrixXf::Zero(6, 1);
  engine::TakeBinding binding;
  EXPECT_TRUE(engine::bindTake(take, "t.c3d", {"F01", "F02"}, {}, binding).ok());
  EXPECT_EQ(binding.face, (std::vector<int>{0, 1}));
  const auto status = engine::bindTake(take, "t.c3d", {"F01", "F03"}, {}, binding);
  EXPECT_EQ(status.text(), "t.c3d: the take has no marker \"F03\" (it has 2 markers)");
}

// The paper's point: one-sided expressions. Localized (left/right regions) recovers a left-only blink and a
// right-only smile; the global solve cannot.
TEST(Retarget, LocalizedRecoversAsymmetricWeightsAndGlobalCannot) {
  Fixture fx;
  const int blink = fx.head.shapeIndex("blink"), smile = fx.head.shapeIndex("smile");
  ASSERT_GE(blink, 0);
  ASSERT_GE(smile, 0);
  // half shapes: <name>_L then <name>_R
  auto half = [&](const std::string& name) {
    for (size_t i = 0; i < fx.head.half_shape_names.size(); ++i)
      if (fx.head.half_shape_names[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int blink_l = half("blink_L"), smile_r = half("smile_R");
  ASSERT_GE(blink_l, 0);
  ASSERT_GE(smile_r, 0);

  // basis: the symmetric shapes, markers in mm (no head motion in the basis)
  const int n = fx.head.symmetric_shape_count;
  engine::RetargetSetup setup;
  for (const auto& m : fx.face)
    setup.face_markers.push_back(m.label);
  for (const auto& m : fx.headm)
    setup.head_markers.push_back(m.label);
  setup.S.resize(3 * fx.face.size(), n + 1);
  for (size_t q = 0; q < fx.face.size(); ++q) {
    const int v = fx.face[q].vertex;
    setup.S.block<3, 1>(3 * q, 0) = 10.0 * fx.head.neutral.V.row(v).transpose().cast<double>();
    for (int i = 0; i < n; ++i)
      setup.S.block<3, 1>(3 * q, i + 1) = 10.0 * fx.head.shapes[i].row(v).transpose().cast<double>();
  }
  for (int i = 0; i < n; ++i)
    setup.shape_names.push_back(fx.head.shape_names[i]);
  Eigen::Matrix3Xd reference(3, 4);
  for (int h = 0; h < 4; ++h)
    reference.col(h) = 10.0 * fx.head.neutral.V.row(fx.headm[h].vertex).transpose().cast<double>();
  setup.stabilizer = engine::HeadStabilizer(reference);

  // the take: left blink 0.9 and right smile 0.6 at once, with head motion
  const int frames = 30;
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(2, frames);
  weights.row(0).setConstant(0.9);
  weights.row(1).setConstant(0.6);
  engine::SyntheticTakeSpec spec;
  spec.head_motion = engine::wobblingHeadMotion(frames, 60.0, Eigen::Vector3d(0, 0, 0), 8.0, 20.0);
  spec.noise_mm = 0.02;
  const std::vector<engine::Mesh::RowsX3f> deltas{fx.delta(fx.head.half_shapes[blink_l]),
                                                  fx.delta(fx.head.half_shapes[smile_r])};
  const engine::Take take = engine::synthesizeTake(fx.head.neutral.V, deltas, weights, fx.allMarkers(), spec);

  auto solve = [&](engine::RetargetSetup s) {
    Eigen::MatrixXd last;
    engine::RetargetSummary summary;
    const auto status = engine::retargetTake(
        s, take, "synthetic",
        [&](int, const Eigen::MatrixXd& W) {
          last = W.rightCols(1);
          return std::string();
        },
        &summary);
    EXPECT_TRUE(status.ok()) << status.text();
    EXPECT_EQ(summary.frames, frames);
    EXPECT_EQ(summary.unsolved_frames, 0);
    return last;
  };

  // localized: a soft left/right split of the markers (the subject's left is +X, u > 0.5)
  engine::RetargetSetup localized = setup;
  localized.region_names = {"left", "right"};
  localized.A.resize(fx.face.size(), 2);
  for (size_t q = 0; q < fx.face.size(); ++q) {
    const double left = fx.face_uv[q].x() > 0.5f ? 1.0 : 0.0;
    localized.A(q, 0) = left;
    localized.A(q, 1) = 1.0 - left;
  }
  const Eigen::MatrixXd W = solve(localized);
  const double left_blink = W(blink, 0), right_blink = W(n + blink, 0);
  const double left_smile = W(smile, 0), right_smile = W(n + smile, 0);
  EXPECT_NEAR(left_blink, 0.9, 0.05);
  EXPECT_NEAR(right_blink, 0.0, 0.05);
  EXPECT_NEAR(left_smile, 0.0, 0.05);
  EXPECT_NEAR(right_smile, 0.6, 0.05);

  // global: one weight per shape cannot be 0.9 on one side and 0 on the other
  engine::RetargetSetup global = setup;
  global.region_names = {"global"};
  global.A = Eigen::MatrixXd::Ones(fx.face.size(), 1);
  const Eigen::MatrixXd G = solve(global);
  EXPECT_GT(std::abs(G(blink, 0) - 0.9), 0.2);
  EXPECT_GT(std::abs(G(smile, 0) - 0.6), 0.1);
}

TEST(Retarget, FramesWithTooFewHeadMarkersRepeatThePreviousWeights) {
  Fixture fx;
  engine::RetargetSetup setup;
  setup.face_markers = {fx.face[0].label, fx.face[1].label, fx.face[2].label};
  for (const auto& m : fx.headm)
    setup.head_markers.push_back(m.label);
  setup.shape_names = {"jawOpen"};
  setup.region_names = {"global"};
  setup.A = Eigen::MatrixXd::Ones(3, 1);
  const int jaw = fx.head.shapeIndex("jawOpen");
  setup.S.resize(9, 2);
  for (int q = 0; q < 3; ++q) {
    setup.S.block<3, 1>(3 * q, 0) = 10.0 * fx.head.neutral.V.row(fx.face[q].vertex).transpose().cast<double>();
    setup.S.block<3, 1>(3 * q, 1) = 10.0 * fx.head.shapes[jaw].row(fx.face[q].vertex).transpose().cast<double>();
  }
  Eigen::Matrix3Xd reference(3, 4);
  for (int h = 0; h < 4; ++h)
    reference.col(h) = 10.0 * fx.head.neutral.V.row(fx.headm[h].vertex).transpose().cast<double>();
  setup.stabilizer = engine::HeadStabilizer(reference);
  std::vector<engine::SyntheticMarker> markers{fx.face[0], fx.face[1], fx.face[2]};
  markers.insert(markers.end(), fx.headm.begin(), fx.headm.end());
  Eigen::MatrixXd weights(1, 10);
  for (int f = 0; f < 10; ++f)
    weights(0, f) = 0.1 * f;
  engine::SyntheticTakeSpec spec;
  spec.occlusions = {{3, 0, 1}, {4, 0, 1}, {5, 6, 7}, {6, 6, 7}}; // frames 0-1 and 6-7 keep only 2 head markers
  const engine::Take take =
      engine::synthesizeTake(fx.head.neutral.V, {fx.delta(fx.head.shapes[jaw])}, weights, markers, spec);
  Eigen::MatrixXd all(1, 10);
  engine::RetargetSummary summary;
  ASSERT_TRUE(engine::retargetTake(
                  setup, take, "t",
                  [&](int first, const Eigen::MatrixXd& W) {
                    all.middleCols(first, W.cols()) = W;
                    return std::string();
                  },
                  &summary)
                  .ok());
  EXPECT_EQ(summary.unsolved_frames, 4);
  EXPECT_EQ(summary.too_few_head_frames, 4);
  EXPECT_EQ(all(0, 0), 0.0); // the neutral's weights for leading unsolved frames
  EXPECT_EQ(all(0, 1), 0.0);
  EXPECT_NEAR(all(0, 5), 0.5, 1e-4);
  EXPECT_EQ(all(0, 6), all(0, 5));
  EXPECT_EQ(all(0, 7), all(0, 5));
  EXPECT_NEAR(all(0, 8), 0.8, 1e-4);
}

} // namespace
