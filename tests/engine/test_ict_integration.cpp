// Integration on the real ICT-FaceKit rig: a project with markers at face vertices, symmetric shapes merged from the
// upstream L/R pairs, left/right masks; a synthetic one-sided take is retargeted through the whole pipeline.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/c3d_writer.h"
#include "engine/mask_png_writer.h"
#include "engine/project.h"
#include "engine/retarget.h"
#include "engine/rig.h"
#include "engine/synthetic_take.h"
#include "shared_data.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

const char* kPairs[] = {"eyeBlink", "mouthSmile", "browDown", "browOuterUp", "cheekPuff", "mouthFrown"};
const char* kSingles[] = {"jawOpen", "mouthPucker"};

TEST(IctIntegration, LocalizedRecoversOneSidedExpressionsOnTheRealRig) {
  const fs::path ict = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(ict / "generic_neutral_mesh.obj");
  test_support::TempDir dir;

  // the rig: symmetric shapes as L + R meshes, the face material paintable
  nlohmann::json shapes = nlohmann::json::array(), basis = nlohmann::json::object();
  int frame = 1;
  for (const char* pair : kPairs) {
    shapes.push_back({{"name", pair},
                      {"mesh", {(ict / (std::string(pair) + "_L.obj")).string(), (ict / (std::string(pair) + "_R.obj")).string()}}});
    basis[pair] = {{"take", "training.c3d"}, {"frame", frame++}};
  }
  for (const char* single : kSingles) {
    shapes.push_back({{"name", single}, {"mesh", (ict / (std::string(single) + ".obj")).string()}});
    basis[single] = {{"take", "training.c3d"}, {"frame", frame++}};
  }
  engine::RigDescription description;
  description.neutral = ict / "generic_neutral_mesh.obj";
  description.mask_materials = {"M_Face"};
  for (const auto& s : shapes) {
    engine::RigShapeSource source{s["name"].get<std::string>(), {}};
    if (s["mesh"].is_array())
      for (const auto& m : s["mesh"]) source.meshes.push_back(m.get<std::string>());
    else
      source.meshes.push_back(s["mesh"].get<std::string>());
    description.shapes.push_back(source);
  }
  engine::Rig rig;
  ASSERT_TRUE(engine::loadRig(description, rig).ok());
  const engine::Mesh& mesh = rig.neutral;

  // face markers at M_Face vertices spread over the face (every 97th face corner), with their UVs;
  // head markers at face-tile vertices that no shape moves
  std::vector<engine::SyntheticMarker> face, head;
  nlohmann::json uv = nlohmann::json::object();
  std::vector<bool> used(mesh.vertexCount(), false);
  auto moved = [&](int v) {
    for (const auto& s : rig.shapes)
      if (s.delta.row(v).norm() > 1e-3f) return true;
    return false;
  };
  for (int f = 0; f < mesh.faceCount() && face.size() < 70; f += 97) {
    if (!rig.paintable_faces[f]) continue;
    const int v = mesh.F(f, 0);
    const Eigen::Vector2f t = mesh.UV.row(mesh.FUV(f, 0)).transpose();
    if (used[v] || !moved(v) || t.y() < 0.15f || t.y() > 0.85f || t.x() < 0.1f || t.x() > 0.9f) continue;
    used[v] = true;
    const std::string name = "F" + std::to_string(face.size());
    face.push_back({name, v});
    uv[name] = {t.x(), t.y()};
  }
  // the back of the head and the neck (ICT vertices 9409-11247): only a slight drift of < 0.01 cm under some shapes
  auto rigid = [&](int v) {
    for (const auto& s : rig.shapes)
      if (s.delta.row(v).norm() > 1e-2f) return false;
    return true;
  };
  for (int v = 9409; v < 11248 && head.size() < 4; v += 457) {
    if (!rigid(v)) continue;
    head.push_back({"H" + std::to_string(head.size()), v});
  }
  ASSERT_GE(face.size(), 50u);
  ASSERT_EQ(head.size(), 4u);
  std::vector<engine::SyntheticMarker> all = face;
  all.insert(all.end(), head.begin(), head.end());

  // training take: neutral, then each project shape at full weight (rig order)
  std::vector<engine::Mesh::RowsX3f> deltas;
  for (const auto& s : rig.shapes) deltas.push_back(s.delta);
  const int n = rig.shapeCount();
  Eigen::MatrixXd training = Eigen::MatrixXd::Zero(n, n + 1);
  for (int i = 0; i < n; ++i) training(i, i + 1) = 1.0;
  engine::SyntheticTakeSpec spec;
  spec.head_motion = engine::wobblingHeadMotion(n + 1, 2.0, Eigen::Vector3d(0, -100, 0), 5.0, 10.0);
  ASSERT_TRUE(engine::writeC3d(dir / "training.c3d", engine::synthesizeTake(mesh.V, deltas, training, all, spec)).ok());

  // the performance: the left eye blinks alone, then the right mouth corner smiles alone (the upstream _L / _R meshes)
  engine::Rig halves;
  engine::RigDescription half_description{description.neutral,
                                          {{"eyeBlink_L", {ict / "eyeBlink_L.obj"}}, {"mouthSmile_R", {ict / "mouthSmile_R.obj"}}},
                                          {"M_Face"}};
  ASSERT_TRUE(engine::loadRig(half_description, halves).ok());
  const int frames = 40;
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(2, frames);
  weights.block(0, 0, 1, 20).setConstant(0.9);
  weights.block(1, 20, 1, 20).setConstant(0.7);
  spec.head_motion = engine::wobblingHeadMotion(frames, 60.0, Eigen::Vector3d(0, -100, 0), 8.0, 20.0);
  spec.noise_mm = 0.05;
  ASSERT_TRUE(engine::writeC3d(dir / "performance.c3d",
                               engine::synthesizeTake(mesh.V, {halves.shapes[0].delta, halves.shapes[1].delta}, weights,
                                                      all, spec))
                  .ok());

  // masks: the subject's left is u > 0.5 in ICT's face tile; a soft seam
  engine::MaskImage masks(256, 256, 2);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const float u = masks.texelCenterU(x);
      const float left = std::clamp((u - 0.48f) / 0.04f, 0.0f, 1.0f);
      masks.at(0, x, y) = left;
      masks.at(1, x, y) = 1.0f - left;
    }
  ASSERT_TRUE(engine::writeMaskPng16(dir / "left.png", masks, 0).ok());
  ASSERT_TRUE(engine::writeMaskPng16(dir / "right.png", masks, 1).ok());

  nlohmann::json face_names = nlohmann::json::array(), head_names = nlohmann::json::array();
  for (const auto& m : face) face_names.push_back(m.label);
  for (const auto& m : head) head_names.push_back(m.label);
  const nlohmann::json document = {
      {"format", "mocapblend-project"},
      {"version", 1},
      {"rig", {{"neutral", description.neutral.string()}, {"shapes", shapes}, {"mask_materials", {"M_Face"}}}},
      {"markers", {{"face", face_names}, {"head", head_names}, {"uv", uv}}},
      {"basis", {{"neutral", {{"take", "training.c3d"}, {"frame", 0}}}, {"shapes", basis}}},
      {"masks", {{{"name", "left"}, {"image", "left.png"}}, {{"name", "right"}, {"image", "right.png"}}}},
      {"takes", {"performance.c3d"}}};
  const fs::path project_file = dir.write("project.json", document.dump(2));

  engine::Project project;
  ASSERT_TRUE(engine::readProject(project_file, project).ok());
  auto solve = [&](engine::SolveMode mode) {
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    engine::RetargetOverrides overrides;
    overrides.mode = mode;
    const auto status = engine::prepareRetarget(project, overrides, cache, setup);
    EXPECT_TRUE(status.ok()) << status.text();
    engine::Status take_status;
    const engine::Take* take = cache.get(project.takes[0], take_status);
    EXPECT_NE(take, nullptr);
    Eigen::MatrixXd W(setup.shapeCount() * setup.regionCount(), frames);
    EXPECT_TRUE(engine::retargetTake(setup, *take, "performance", [&](int first, const Eigen::MatrixXd& chunk) {
                  W.middleCols(first, chunk.cols()) = chunk;
                  return std::string();
                }).ok());
    return W;
  };
  const int blink = rig.shapeIndex("eyeBlink"), smile = rig.shapeIndex("mouthSmile");
  const Eigen::MatrixXd L = solve(engine::SolveMode::localized);
  // regions: left (rows 0..n-1), right (rows n..2n-1)
  EXPECT_NEAR(L(blink, 10), 0.9, 0.08);
  EXPECT_LT(L(n + blink, 10), 0.08);
  EXPECT_NEAR(L(n + smile, 30), 0.7, 0.1);
  EXPECT_LT(L(smile, 30), 0.12);
  // one weight per shape for the whole face cannot be 0.9 on one side and 0 on the other
  const Eigen::MatrixXd G = solve(engine::SolveMode::global);
  EXPECT_GT(std::abs(G(blink, 10) - 0.9), 0.25);
}

}  // namespace
