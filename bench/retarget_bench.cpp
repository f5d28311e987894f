// End-to-end retargeting benchmark: load the project, stabilize, solve, write the CSV, for a one-minute 120 fps
// take with 85 face markers, 53 shapes and 4 regions (the target: under 1 s).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "bench_markers.h"
#include "engine/io/c3d_writer.h"
#include "engine/io/mask_png_writer.h"
#include "engine/io/obj_mesh_writer.h"
#include "engine/io/take_io.h"
#include "engine/project/project.h"
#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/sample_masks.h"
#include "engine/sample/synthetic_take.h"
#include "engine/solve/retarget.h"

namespace {

namespace fs = std::filesystem;

constexpr int kShapes = 53, kFaceMarkers = 85, kRegions = 4, kFrames = 7200;
constexpr double kRate = 120.0;

// Writes the benchmark project once into a temporary folder and returns its project file.
fs::path benchProject() {
  static fs::path project_file;
  if (!project_file.empty()) return project_file;
  const fs::path dir = fs::temp_directory_path() / "mocapblend-retarget-bench";
  fs::create_directories(dir);
  engine::SampleHeadOptions options;
  options.columns = 96;
  options.rings = 72;
  const engine::SampleHead head = engine::makeSampleHead(options);

  // 53 shapes: the 16 full shapes, the 28 halves, and 9 sums of two shapes
  std::vector<engine::Mesh::RowsX3f> deltas;
  std::vector<std::string> names;
  for (size_t i = 0; i < head.shapes.size(); ++i) {
    deltas.push_back(head.shapes[i] - head.neutral.V);
    names.push_back(head.shape_names[i]);
  }
  for (size_t i = 0; i < head.half_shapes.size(); ++i) {
    deltas.push_back(head.half_shapes[i] - head.neutral.V);
    names.push_back(head.half_shape_names[i]);
  }
  for (int i = 0; static_cast<int>(deltas.size()) < kShapes; ++i) {
    deltas.push_back(deltas[i] + deltas[i + 3]);
    names.push_back(names[i] + "_" + names[i + 3]);
  }

  // 85 face markers: the sample's 43 plus skin vertices spread over the face; its 4 head markers
  const bench::BenchMarkers layout = bench::benchMarkers(head, kFaceMarkers);
  const std::vector<engine::SyntheticMarker>& markers = layout.face;
  const std::vector<engine::SyntheticMarker>& head_markers = layout.head;
  const std::map<std::string, Eigen::Vector2d>& uv = layout.uv;
  const std::vector<engine::SyntheticMarker> all = layout.all();
  const engine::Mesh& mesh = head.neutral;

  engine::Project project;
  project.rig.neutral = dir / "neutral.obj";
  engine::writeObjMesh(project.rig.neutral, mesh);
  // retargeting reads only the neutral's UV layout; the shapes' geometry comes from the training take
  for (const auto& name : names)
    project.rig.shapes.push_back({name, {project.rig.neutral}});
  project.rig.mask_materials = {"M_Face"};
  for (const auto& m : markers)
    project.face_markers.push_back(m.label);
  for (const auto& m : head_markers)
    project.head_markers.push_back(m.label);
  project.marker_uv = uv;

  // training take: neutral then one frame per shape
  Eigen::MatrixXd training = Eigen::MatrixXd::Zero(kShapes, kShapes + 1);
  for (int i = 0; i < kShapes; ++i)
    training(i, i + 1) = 1.0;
  engine::SyntheticTakeSpec spec;
  spec.rate = kRate;
  spec.noise_mm = 0.05;
  const fs::path training_path = dir / "training.c3d";
  engine::writeC3d(training_path, engine::synthesizeTake(mesh.V, deltas, training, all, spec));
  project.basis_neutral = {training_path, 0, 0};
  for (int i = 0; i < kShapes; ++i)
    project.basis_shapes[names[i]] = {training_path, i + 1, i + 1};

  // the performance: smoothly varying sparse weights, head motion, noise
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(kShapes, kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int i = 0; i < kShapes; i += 5)
      weights(i, f) = 0.1 * std::max(0.0, std::sin(0.002 * f * (i + 3) + i));
  spec.noise_mm = 0.2;
  spec.head_motion = engine::wobblingHeadMotion(kFrames, kRate, Eigen::Vector3d(0, -80, -20), 6.0, 15.0);
  const fs::path take_path = dir / "performance.c3d";
  engine::writeC3d(take_path, engine::synthesizeTake(mesh.V, deltas, weights, all, spec));
  project.takes = {take_path};

  const engine::SampleMasks sets = engine::makeSampleMasks(1024, 1024, head.nose_base_v);
  const engine::MaskImage quadrants = engine::sampleQuadrantMasks(sets);
  for (int k = 0; k < kRegions; ++k) {
    const fs::path path = dir / ("mask" + std::to_string(k) + ".png");
    engine::writeMaskPng16(path, quadrants, k);
    project.masks.push_back({"region" + std::to_string(k), path});
  }
  engine::writeProject(dir / "project.json", project);
  project_file = dir / "project.json";
  return project_file;
}

// Everything `mocapblend retarget PROJECT --out FILE.csv` does.
void BM_RetargetOneMinuteEndToEnd(benchmark::State& state) {
  const fs::path project_file = benchProject();
  const fs::path out = project_file.parent_path() / "weights.csv";
  for (auto _ : state) {
    engine::Project project;
    if (auto s = engine::readProject(project_file, project); !s) state.SkipWithError(s.text().c_str());
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    if (auto s = engine::prepareRetarget(project, {}, cache, setup); !s) state.SkipWithError(s.text().c_str());
    engine::Status status;
    const engine::Take* take = cache.get(project.takes.front(), status);
    if (!take) state.SkipWithError(status.text().c_str());
    engine::RetargetSummary summary;
    status = engine::retargetToCsv(setup, *take, project.takes.front().string(), out, &summary);
    if (!status) state.SkipWithError(status.text().c_str());
    state.counters["frames"] = summary.frames;
    state.counters["markers"] = setup.markerCount();
    state.counters["shapes"] = setup.shapeCount();
    state.counters["regions"] = setup.regionCount();
    state.counters["fit_rms_mm"] = summary.mean_fit_rms;
  }
}
BENCHMARK(BM_RetargetOneMinuteEndToEnd)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

// The solve alone (stabilize + solve, no I/O), for the same take.
void BM_RetargetSolveOnly(benchmark::State& state) {
  const fs::path project_file = benchProject();
  engine::Project project;
  engine::readProject(project_file, project);
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  engine::prepareRetarget(project, {}, cache, setup);
  engine::Status status;
  const engine::Take* take = cache.get(project.takes.front(), status);
  for (auto _ : state) {
    engine::retargetTake(setup, *take, "bench", [](int, const Eigen::MatrixXd&) { return std::string(); });
  }
  state.counters["region_frames"] =
      benchmark::Counter(static_cast<double>(kFrames) * kRegions, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RetargetSolveOnly)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
