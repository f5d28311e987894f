#pragma once
// The paper's Figure 2 on the real ICT-FaceKit rig: symmetric shapes merged from the upstream L/R pairs, face markers
// at face vertices, a training take posing each merged shape, and a performance posed by the *split* shapes (one-sided
// expressions the merged rig can only reach with localized weights), under a wobbling head. Left/right masks with a
// soft seam. Used by tests/engine/test_ict_integration.cpp and bench/results/figure2_results.cpp.
#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/io/c3d_writer.h"
#include "engine/io/mask_png_writer.h"
#include "engine/project/rig.h"
#include "engine/sample/synthetic_take.h"

namespace test_support {

struct IctOneSidedProject {
  std::filesystem::path project_file;
  engine::Rig rig;    // the merged rig (the project's)
  engine::Rig halves; // the split shapes that pose the performance, in `performance_shapes` order
  std::vector<std::string> performance_shapes;
  Eigen::MatrixXd performance_weights; // #performance_shapes by #frames: the ground truth
  std::vector<engine::SyntheticMarker> face, head;
};

// The performance: a left wink, then a right half smile, then both at once with a right brow raise; 20 frames each.
// @return "" or what failed
inline std::string writeIctOneSidedProject(const std::filesystem::path& dir, const std::filesystem::path& ict,
                                           IctOneSidedProject& out) {
  namespace fs = std::filesystem;
  const char* pairs[] = {"eyeBlink", "mouthSmile", "browDown", "browOuterUp", "cheekPuff", "mouthFrown"};
  const char* singles[] = {"jawOpen", "mouthPucker"};
  fs::create_directories(dir);
  nlohmann::json shapes = nlohmann::json::array(), basis = nlohmann::json::object();
  engine::RigDescription description{ict / "generic_neutral_mesh.obj", {}, {"M_Face"}};
  int frame = 1;
  for (const char* pair : pairs) {
    const std::vector<fs::path> meshes = {ict / (std::string(pair) + "_L.obj"), ict / (std::string(pair) + "_R.obj")};
    shapes.push_back({{"name", pair}, {"mesh", {meshes[0].string(), meshes[1].string()}}});
    description.shapes.push_back({pair, meshes});
    basis[pair] = {{"take", "training.c3d"}, {"frame", frame++}};
  }
  for (const char* single : singles) {
    const fs::path mesh = ict / (std::string(single) + ".obj");
    shapes.push_back({{"name", single}, {"mesh", mesh.string()}});
    description.shapes.push_back({single, {mesh}});
    basis[single] = {{"take", "training.c3d"}, {"frame", frame++}};
  }
  if (engine::Status s = engine::loadRig(description, out.rig); !s) return s.text();
  const engine::Mesh& mesh = out.rig.neutral;

  // face markers at M_Face vertices spread over the face (every 97th face corner), with their UVs;
  // head markers on the back of the head and the neck (ICT vertices 9409-11247), which move < 0.01 cm under any shape
  nlohmann::json uv = nlohmann::json::object();
  std::vector<bool> used(static_cast<size_t>(mesh.vertexCount()), false);
  const auto largest_motion = [&](int v) {
    float largest = 0.0f;
    for (const auto& s : out.rig.shapes)
      largest = std::max(largest, s.delta.row(v).norm());
    return largest;
  };
  out.face.clear();
  out.head.clear();
  for (int f = 0; f < mesh.faceCount() && out.face.size() < 70; f += 97) {
    if (!out.rig.paintable_faces[static_cast<size_t>(f)]) continue;
    const int v = mesh.F(f, 0);
    const Eigen::Vector2f t = mesh.UV.row(mesh.FUV(f, 0)).transpose();
    if (used[static_cast<size_t>(v)] || largest_motion(v) <= 1e-3f || t.y() < 0.15f || t.y() > 0.85f || t.x() < 0.1f ||
        t.x() > 0.9f)
      continue;
    used[static_cast<size_t>(v)] = true;
    const std::string name = "F" + std::to_string(out.face.size());
    out.face.push_back({name, v});
    uv[name] = {t.x(), t.y()};
  }
  for (int v = 9409; v < 11248 && out.head.size() < 4; v += 457)
    if (largest_motion(v) <= 1e-2f) out.head.push_back({"H" + std::to_string(out.head.size()), v});
  if (out.face.size() < 50 || out.head.size() != 4) return "too few marker vertices on the ICT rig";
  std::vector<engine::SyntheticMarker> all = out.face;
  all.insert(all.end(), out.head.begin(), out.head.end());

  // training take: neutral, then each project shape at full weight (rig order)
  std::vector<engine::Mesh::RowsX3f> deltas;
  for (const auto& s : out.rig.shapes)
    deltas.push_back(s.delta);
  const int n = out.rig.shapeCount();
  Eigen::MatrixXd training = Eigen::MatrixXd::Zero(n, n + 1);
  for (int i = 0; i < n; ++i)
    training(i, i + 1) = 1.0;
  engine::SyntheticTakeSpec spec;
  spec.head_motion = engine::wobblingHeadMotion(n + 1, 2.0, Eigen::Vector3d(0, -100, 0), 5.0, 10.0);
  if (engine::Status s =
          engine::writeC3d(dir / "training.c3d", engine::synthesizeTake(mesh.V, deltas, training, all, spec));
      !s)
    return s.text();

  // the performance, posed by the upstream split meshes
  out.performance_shapes = {"eyeBlink_L", "mouthSmile_R", "browOuterUp_R"};
  engine::RigDescription half_description{description.neutral, {}, {"M_Face"}};
  for (const auto& name : out.performance_shapes)
    half_description.shapes.push_back({name, {ict / (name + ".obj")}});
  if (engine::Status s = engine::loadRig(half_description, out.halves); !s) return s.text();
  const int frames = 60;
  out.performance_weights = Eigen::MatrixXd::Zero(3, frames);
  out.performance_weights.block(0, 0, 1, 20).setConstant(0.9);  // a left wink
  out.performance_weights.block(1, 20, 1, 20).setConstant(0.7); // a right half smile
  out.performance_weights.block(0, 40, 1, 20).setConstant(0.6); // then a wink, a smile and a right brow together
  out.performance_weights.block(1, 40, 1, 20).setConstant(0.5);
  out.performance_weights.block(2, 40, 1, 20).setConstant(0.8);
  spec.head_motion = engine::wobblingHeadMotion(frames, 60.0, Eigen::Vector3d(0, -100, 0), 8.0, 20.0);
  spec.noise_mm = 0.05;
  std::vector<engine::Mesh::RowsX3f> half_deltas;
  for (const auto& s : out.halves.shapes)
    half_deltas.push_back(s.delta);
  if (engine::Status s = engine::writeC3d(
          dir / "performance.c3d", engine::synthesizeTake(mesh.V, half_deltas, out.performance_weights, all, spec));
      !s)
    return s.text();

  // masks: the subject's left is u > 0.5 in ICT's face tile; a soft seam
  engine::MaskImage masks(256, 256, 2);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const float left = std::clamp((masks.texelCenterU(x) - 0.48f) / 0.04f, 0.0f, 1.0f);
      masks.at(0, x, y) = left;
      masks.at(1, x, y) = 1.0f - left;
    }
  if (engine::Status s = engine::writeMaskPng16(dir / "left.png", masks, 0); !s) return s.text();
  if (engine::Status s = engine::writeMaskPng16(dir / "right.png", masks, 1); !s) return s.text();

  nlohmann::json face_names = nlohmann::json::array(), head_names = nlohmann::json::array();
  for (const auto& m : out.face)
    face_names.push_back(m.label);
  for (const auto& m : out.head)
    head_names.push_back(m.label);
  const nlohmann::json document = {
      {"format", "mocapblend-project"},
      {"version", 1},
      {"rig", {{"neutral", description.neutral.string()}, {"shapes", shapes}, {"mask_materials", {"M_Face"}}}},
      {"markers", {{"face", face_names}, {"head", head_names}, {"uv", uv}}},
      {"basis", {{"neutral", {{"take", "training.c3d"}, {"frame", 0}}}, {"shapes", basis}}},
      {"masks", {{{"name", "left"}, {"image", "left.png"}}, {{"name", "right"}, {"image", "right.png"}}}},
      {"solver", {{"regularization", "relative"}}},
      {"takes", {"performance.c3d"}}};
  out.project_file = dir / "project.json";
  std::FILE* file = std::fopen(out.project_file.string().c_str(), "w");
  if (!file) return "cannot write " + out.project_file.string();
  const std::string text = document.dump(2);
  std::fwrite(text.data(), 1, text.size(), file);
  std::fclose(file);
  return "";
}

} // namespace test_support
