// suggest-basis benchmark: find every shape's hold in a one-minute 120 fps range-of-motion take with 85 face markers
// and 53 shapes (the target: under 1 s). The take is read once; each iteration stabilizes every frame,
// predicts the shapes' marker motion from the rig and matches it.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "bench_markers.h"
#include "engine/io/c3d_writer.h"
#include "engine/project/paintable_faces.h"
#include "engine/project/project.h"
#include "engine/sample/sample_head.h"
#include "engine/sample/sample_markers.h"
#include "engine/sample/synthetic_take.h"
#include "engine/suggest/take_basis_suggestion.h"

namespace {

namespace fs = std::filesystem;

constexpr int kShapes = 53, kFaceMarkers = 85, kFrames = 7200;
constexpr double kRate = 120.0;

struct BenchCase {
  engine::Project project;
  engine::Rig rig;
  fs::path take;
};

// The rig (the sample head's 16 shapes, 28 halves and 9 sums: 53), 85 face markers and a take holding each shape in
// turn (ramps and holds, head motion, noise), written once into a temporary folder.
const BenchCase& benchCase() {
  static BenchCase c;
  if (!c.take.empty()) return c;
  const fs::path dir = fs::temp_directory_path() / "mocapblend-basis-bench";
  fs::create_directories(dir);
  engine::SampleHeadOptions options;
  options.columns = 96;
  options.rings = 72;
  const engine::SampleHead head = engine::makeSampleHead(options);
  c.rig.neutral = head.neutral;
  engine::paintableFaces(head.neutral, {"M_Face"}, "neutral", c.rig.paintable_faces);
  for (size_t i = 0; i < head.shapes.size(); ++i)
    c.rig.shapes.push_back({head.shape_names[i], head.shapes[i] - head.neutral.V});
  for (size_t i = 0; i < head.half_shapes.size(); ++i)
    c.rig.shapes.push_back({head.half_shape_names[i], head.half_shapes[i] - head.neutral.V});
  for (int i = 0; c.rig.shapeCount() < kShapes; ++i)
    c.rig.shapes.push_back(
        {c.rig.shapes[i].name + "_" + c.rig.shapes[i + 3].name, c.rig.shapes[i].delta + c.rig.shapes[i + 3].delta});

  const bench::BenchMarkers layout = bench::benchMarkers(head, kFaceMarkers);
  c.project.marker_uv = layout.uv;
  for (const auto& m : layout.face)
    c.project.face_markers.push_back(m.label);
  for (const auto& m : layout.head)
    c.project.head_markers.push_back(m.label);
  const std::vector<engine::SyntheticMarker> all = layout.all();
  const engine::Mesh& mesh = head.neutral;

  // each shape in turn: ramp up, hold, ramp down
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(kShapes, kFrames);
  const int slot = kFrames / kShapes;
  for (int i = 0; i < kShapes; ++i)
    for (int k = 0; k < slot; ++k)
      weights(i, i * slot + k) = std::min(1.0, 3.0 * std::sin(3.14159 * k / slot));
  std::vector<engine::Mesh::RowsX3f> deltas;
  for (const auto& s : c.rig.shapes)
    deltas.push_back(s.delta);
  engine::SyntheticTakeSpec spec;
  spec.rate = kRate;
  spec.noise_mm = 0.2;
  spec.head_motion = engine::wobblingHeadMotion(kFrames, kRate, Eigen::Vector3d(0, -80, -20), 6.0, 15.0);
  c.take = dir / "rom.c3d";
  engine::writeC3d(c.take, engine::synthesizeTake(mesh.V, deltas, weights, all, spec));
  c.project.file = dir / "project.json";
  c.project.basis_neutral = {c.take, 0, 0};
  return c;
}

void BM_SuggestBasisOneMinute(benchmark::State& state) {
  const BenchCase& c = benchCase();
  engine::TakeCache cache; // the take is read once, as the CLI does
  engine::TakeBasisSuggestion suggestion;
  for (auto _ : state) {
    if (auto s = engine::suggestBasisFromTakes(c.project, c.rig, {c.take}, {}, cache, suggestion); !s)
      state.SkipWithError(s.text().c_str());
  }
  int confident = 0;
  for (const auto& s : suggestion.shapes)
    confident += s.confident;
  state.counters["frames"] = kFrames;
  state.counters["shapes"] = static_cast<double>(suggestion.shapes.size());
  state.counters["markers"] = static_cast<double>(c.project.face_markers.size());
  state.counters["confident"] = confident;
}
BENCHMARK(BM_SuggestBasisOneMinute)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
