#include "engine/sample/sample_project.h"

#include <cmath>
#include <map>

#include "engine/io/c3d_writer.h"
#include "engine/io/file_transaction.h"
#include "engine/io/mask_png_writer.h"
#include "engine/io/obj_mesh_writer.h"
#include "engine/io/trc_writer.h"
#include "engine/project/project.h"
#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/sample_masks.h"
#include "engine/sample/synthetic_take.h"

namespace engine {
namespace {

namespace fs = std::filesystem;

constexpr double kRate = 60.0;
constexpr int kPerformanceFrames = 600; // 10 s at 60 fps
constexpr int kMaskSize = 1024;

// One expression in the performance: a raised-cosine bump of a (half) shape's weight.
struct Event {
  const char* shape; // a half shape ("blink_L") or an asymmetric extra ("jawLeft")
  double start, end; // seconds
  double amplitude;
};

// The performance script: one-sided blinks, smiles and brows first, then symmetric and mixed expressions.
const Event kScript[] = {
    {"blink_L", 0.6, 1.0, 1.0},       {"blink_R", 1.4, 1.8, 1.0},      {"blink_L", 2.2, 2.5, 1.0},
    {"blink_R", 2.2, 2.5, 1.0},       {"smile_L", 2.6, 4.2, 0.8},      {"smile_R", 3.8, 5.2, 0.7},
    {"browRaise_L", 4.4, 5.6, 0.9},   {"browFrown_R", 5.4, 6.6, 0.8},  {"jawOpen_L", 6.0, 7.6, 0.7},
    {"jawOpen_R", 6.0, 7.6, 0.7},     {"eyeSquint_R", 6.8, 7.8, 0.6},  {"pucker_L", 7.6, 8.6, 0.6},
    {"pucker_R", 7.6, 8.6, 0.6},      {"cheekPuff_L", 8.2, 9.2, 0.8},  {"noseWrinkle_L", 8.8, 9.8, 0.5},
    {"noseWrinkle_R", 8.8, 9.8, 0.5}, {"mouthFrown_L", 9.0, 9.9, 0.6}, {"jawLeft", 9.2, 9.9, 0.4},
};

double bump(double t, const Event& e) {
  if (t <= e.start || t >= e.end) return 0.0;
  return e.amplitude * 0.5 * (1.0 - std::cos(2.0 * M_PI * (t - e.start) / (e.end - e.start)));
}

} // namespace

Status writeSampleProject(const fs::path& dir, SampleProjectSummary* summary) {
  // every file is staged and committed at once: a failed or killed run leaves no half project and no empty folder
  FileTransaction tx;
  if (Status s = tx.begin(dir); !s) return s;
  const auto named = [](Status s, const fs::path& path) {
    if (!s) s.file = path.string();
    return s;
  };
  SampleHeadOptions options;
  options.columns = 96; // about 7,700 vertices: a recognisable head that keeps the committed sample small
  options.rings = 72;
  const SampleHead head = makeSampleHead(options);
  const std::vector<SampleMarker> markers = sampleMarkerVertices(head);

  // rig: the neutral and the shapes; "smile" comes as its two halves to show multi-mesh shapes
  Project project;
  project.file = fs::absolute(dir / "project.json");
  project.rig.neutral = fs::absolute(dir / "rig/neutral.obj");
  project.rig.mask_materials = {"M_Face"};
  if (Status s = named(writeObjMesh(tx.stage(project.rig.neutral), head.neutral), project.rig.neutral); !s) return s;
  std::map<std::string, const Mesh::RowsX3f*> halves;
  for (size_t h = 0; h < head.half_shape_names.size(); ++h)
    halves[head.half_shape_names[h]] = &head.half_shapes[h];
  for (size_t i = 0; i < head.shape_names.size(); ++i) {
    const std::string& name = head.shape_names[i];
    RigShapeSource source{name, {}};
    if (name == "smile") {
      for (const char* side : {"_L", "_R"}) {
        const fs::path path = fs::absolute(dir / ("rig/" + name + side + ".obj"));
        if (Status s = named(writeObjMesh(tx.stage(path), head.neutral, halves.at(name + side)), path); !s) return s;
        source.meshes.push_back(path);
      }
    } else {
      const fs::path path = fs::absolute(dir / ("rig/" + name + ".obj"));
      if (Status s = named(writeObjMesh(tx.stage(path), head.neutral, &head.shapes[i]), path); !s) return s;
      source.meshes.push_back(path);
    }
    project.rig.shapes.push_back(source);
  }

  // markers
  std::vector<SyntheticMarker> glued;
  for (const auto& m : markers) {
    glued.push_back({m.name, m.vertex});
    if (m.rigid) {
      project.head_markers.push_back(m.name);
    } else {
      project.face_markers.push_back(m.name);
      project.marker_uv[m.name] = m.uv.cast<double>();
    }
  }
  const Eigen::Vector3d pivot_mm = 10.0 * Eigen::Vector3d(0.0, -8.0, -2.0); // about the top of the neck

  // training take: frame 0 the neutral, frame i+1 shape i at full weight, the head moving between poses
  std::vector<Mesh::RowsX3f> shape_deltas;
  for (const auto& s : head.shapes)
    shape_deltas.push_back(s - head.neutral.V);
  const int poses = static_cast<int>(head.shapes.size()) + 1;
  Eigen::MatrixXd training_weights = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(shape_deltas.size()), poses);
  for (int i = 0; i + 1 < poses; ++i)
    training_weights(i, i + 1) = 1.0;
  SyntheticTakeSpec training_spec;
  training_spec.rate = kRate;
  training_spec.noise_mm = 0.05;
  training_spec.seed = 7;
  training_spec.head_motion = wobblingHeadMotion(poses, 2.0, pivot_mm, 4.0, 10.0);
  const Take training = synthesizeTake(head.neutral.V, shape_deltas, training_weights, glued, training_spec);
  const fs::path training_c3d = fs::absolute(dir / "takes/training.c3d");
  if (Status s = named(writeC3d(tx.stage(training_c3d), training), training_c3d); !s) return s;
  if (Status s = named(writeTrc(tx.stage(dir / "takes/training.trc"), training), dir / "takes/training.trc"); !s)
    return s;
  project.basis_neutral = {training_c3d, 0, 0};
  for (int i = 0; i + 1 < poses; ++i)
    project.basis_shapes[head.shape_names[i]] = {training_c3d, i + 1, i + 1};

  // performance take: the script drives the half shapes (one-sided) and the asymmetric extras
  std::vector<Mesh::RowsX3f> performance_deltas;
  std::map<std::string, int> row;
  for (size_t h = 0; h < head.half_shape_names.size(); ++h) {
    row[head.half_shape_names[h]] = static_cast<int>(performance_deltas.size());
    performance_deltas.push_back(head.half_shapes[h] - head.neutral.V);
  }
  for (int i = head.symmetric_shape_count; i < static_cast<int>(head.shapes.size()); ++i) {
    row[head.shape_names[i]] = static_cast<int>(performance_deltas.size());
    performance_deltas.push_back(shape_deltas[i]);
  }
  Eigen::MatrixXd weights =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(performance_deltas.size()), kPerformanceFrames);
  for (int f = 0; f < kPerformanceFrames; ++f)
    for (const Event& e : kScript)
      weights(row.at(e.shape), f) += bump(f / kRate, e);
  SyntheticTakeSpec spec;
  spec.rate = kRate;
  spec.noise_mm = 0.15;
  spec.seed = 11;
  spec.head_motion = wobblingHeadMotion(kPerformanceFrames, kRate, pivot_mm, 6.0, 15.0);
  const int face = static_cast<int>(project.face_markers.size());
  spec.occlusions = {{5, 100, 130}, {20, 300, 310}, {33, 450, 500}, {face + 3, 200, 260}};
  const Take performance = synthesizeTake(head.neutral.V, performance_deltas, weights, glued, spec);
  const fs::path performance_c3d = fs::absolute(dir / "takes/performance.c3d");
  const fs::path performance_trc = fs::absolute(dir / "takes/performance.trc");
  if (Status s = named(writeC3d(tx.stage(performance_c3d), performance), performance_c3d); !s) return s;
  if (Status s = named(writeTrc(tx.stage(performance_trc), performance), performance_trc); !s) return s;
  project.takes = {performance_c3d, performance_trc};

  // masks: soft quadrants, the product of the left/right and upper/lower sets
  const SampleMasks sets = makeSampleMasks(kMaskSize, kMaskSize, head.nose_base_v);
  const MaskImage quadrants = sampleQuadrantMasks(sets);
  const auto& names = sampleQuadrantNames();
  for (int k = 0; k < 4; ++k) {
    const fs::path path = fs::absolute(dir / ("masks/" + names[k] + ".png"));
    if (Status s = named(writeMaskPng16(tx.stage(path), quadrants, k), path); !s) return s;
    project.masks.push_back({names[k], path});
  }

  project.mode = SolveMode::localized;
  if (Status s = writeProject(dir / "project.json", project, tx.stage(dir / "project.json")); !s) return s;
  if (Status s = tx.commit(); !s) return s;
  if (summary) {
    summary->project = (dir / "project.json").string();
    summary->vertices = head.neutral.vertexCount();
    summary->shapes = static_cast<int>(project.rig.shapes.size());
    summary->face_markers = face;
    summary->head_markers = static_cast<int>(project.head_markers.size());
    summary->performance_frames = kPerformanceFrames;
  }
  return Status::success();
}

} // namespace engine
