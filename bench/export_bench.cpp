// glTF export benchmarks (issue 5's target: a one-minute, 120 fps take on the ICT rig with 4 regions to .glb in
// under 2 s). The ICT rig (26,719 vertices, 25 shapes from ../shared/data/ict-facekit) with four soft quadrant masks
// and a synthetic one-minute take (85 face markers glued to vertices, head motion, noise) are set up once, outside
// the timings:
// - BM_GltfWriteOneMinute: the writer alone (writeGltf: seam split, 100 region-split targets, the 7,200-key
//   animation, the .glb written atomically), from weights already in memory;
// - BM_GltfSolveAndWriteOneMinute: solve every frame (solveTakeWeights) and write the .glb, from the rig, masks and
//   take already loaded: what `retarget --out x.glb` does after reading its inputs;
// - BM_GltfRetargetEndToEnd: everything `mocapblend retarget PROJECT --out x.glb` does, reading the project, the
//   25 OBJ meshes, the masks and the takes too.
// Counters: file_MB, targets, sparse, dense, zero (skipped), vertices (glTF, after the seam split). Time is wall-clock;
// CPU is the whole process's CPU time (the solve runs on a thread pool), which a loaded, shared machine inflates less.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/export/gltf_writer.h"
#include "engine/io/c3d_writer.h"
#include "engine/io/mask_png_writer.h"
#include "engine/project/project.h"
#include "engine/sample/synthetic_take.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "ict_fixture.h"

namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 7200, kFaceMarkers = 85, kRegions = static_cast<int>(test_support::kIctQuadrants.size());
constexpr double kRate = 120.0;

// Everything set up once: the project on disk, and the loaded setup, take, rig and solved weights.
struct Bench {
  std::string problem; // non-empty when the set-up failed (no ICT data, ...)
  fs::path dir, project_file;
  engine::Project project;
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  const engine::Take* take = nullptr;
  engine::RegionRig rig;
  engine::TakeWeights weights;
};

std::string writeProject(Bench& b) {
  const fs::path ict = fs::path(MOCAPBLEND_SHARED_DATA) / "ict-facekit";
  if (!fs::exists(ict / "generic_neutral_mesh.obj")) return "ICT data not found in " + ict.string();
  b.dir = fs::temp_directory_path() / "mocapblend-export-bench";
  fs::create_directories(b.dir);
  engine::Project& project = b.project;
  project.rig = test_support::ictRigDescription(ict);
  engine::Rig rig;
  if (auto s = engine::loadRig(project.rig, rig); !s) return s.text();
  const engine::Mesh& mesh = rig.neutral;

  // face markers on paintable face corners that some shape moves, head markers on the back of the head
  std::vector<engine::SyntheticMarker> face, head;
  std::vector<bool> used(static_cast<size_t>(mesh.vertexCount()), false);
  auto moved = [&](int v, float by) {
    for (const auto& s : rig.shapes)
      if (s.delta.row(v).norm() > by) return true;
    return false;
  };
  for (int f = 0; f < mesh.faceCount() && static_cast<int>(face.size()) < kFaceMarkers; f += 61) {
    if (!rig.paintable_faces[static_cast<size_t>(f)]) continue;
    const int v = mesh.F(f, 0);
    const Eigen::Vector2f t = mesh.UV.row(mesh.FUV(f, 0)).transpose();
    if (used[static_cast<size_t>(v)] || !moved(v, 1e-3f) || t.y() < 0.15f || t.y() > 0.85f || t.x() < 0.1f ||
        t.x() > 0.9f)
      continue;
    used[static_cast<size_t>(v)] = true;
    const std::string name = "F" + std::to_string(face.size());
    face.push_back({name, v});
    project.face_markers.push_back(name);
    project.marker_uv[name] = t.cast<double>();
  }
  for (int v = 9409; v < 11248 && head.size() < 4; v += 457) {
    if (moved(v, 1e-2f)) continue;
    head.push_back({"H" + std::to_string(head.size()), v});
    project.head_markers.push_back(head.back().label);
  }
  std::vector<engine::SyntheticMarker> all = face;
  all.insert(all.end(), head.begin(), head.end());

  // training take (neutral, then one frame per shape) and the one-minute performance
  std::vector<engine::Mesh::RowsX3f> deltas;
  for (const auto& s : rig.shapes)
    deltas.push_back(s.delta);
  const int n = rig.shapeCount();
  Eigen::MatrixXd training = Eigen::MatrixXd::Zero(n, n + 1);
  for (int i = 0; i < n; ++i)
    training(i, i + 1) = 1.0;
  engine::SyntheticTakeSpec spec;
  spec.rate = kRate;
  spec.noise_mm = 0.05;
  const fs::path training_path = b.dir / "training.c3d";
  if (auto s = engine::writeC3d(training_path, engine::synthesizeTake(mesh.V, deltas, training, all, spec)); !s)
    return s.text();
  project.basis_neutral = {training_path, 0, 0};
  for (int i = 0; i < n; ++i)
    project.basis_shapes[test_support::kIctShapes[i]] = {training_path, i + 1, i + 1};
  Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(n, kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int i = 0; i < n; i += 3)
      weights(i, f) = 0.5 * std::max(0.0, std::sin(0.002 * f * (i + 3) + i));
  spec.noise_mm = 0.2;
  spec.head_motion = engine::wobblingHeadMotion(kFrames, kRate, Eigen::Vector3d(0, -100, 0), 6.0, 15.0);
  const fs::path take_path = b.dir / "performance.c3d";
  if (auto s = engine::writeC3d(take_path, engine::synthesizeTake(mesh.V, deltas, weights, all, spec)); !s)
    return s.text();
  project.takes = {take_path};

  // four soft quadrants of the face tile
  const engine::MaskImage masks = test_support::ictQuadrantMasks(1024);
  for (int k = 0; k < kRegions; ++k) {
    const char* name = test_support::kIctQuadrants[k];
    const fs::path path = b.dir / (std::string(name) + ".png");
    if (auto s = engine::writeMaskPng16(path, masks, k); !s) return s.text();
    project.masks.push_back({name, path});
  }
  b.project_file = b.dir / "project.json";
  if (auto s = engine::writeProject(b.project_file, project); !s) return s.text();
  return "";
}

Bench& bench() {
  static Bench b = [] {
    Bench setup;
    setup.problem = writeProject(setup);
    if (!setup.problem.empty()) return setup;
    if (auto s = engine::readProject(setup.project_file, setup.project); !s) setup.problem = s.text();
    if (auto s = engine::prepareRetarget(setup.project, {}, setup.cache, setup.setup); setup.problem.empty() && !s)
      setup.problem = s.text();
    engine::Status status;
    if (setup.problem.empty() && !(setup.take = setup.cache.get(setup.project.takes.front(), status)))
      setup.problem = status.text();
    if (auto s = engine::loadRegionRig(setup.project, setup.setup.mode, setup.rig); setup.problem.empty() && !s)
      setup.problem = s.text();
    if (setup.problem.empty())
      if (auto s = engine::solveTakeWeights(setup.setup, setup.project, *setup.take, "performance.c3d", setup.weights);
          !s)
        setup.problem = s.text();
    if (!setup.problem.empty()) std::fprintf(stderr, "export_bench: %s\n", setup.problem.c_str());
    return setup;
  }();
  return b;
}

void countersOf(benchmark::State& state, const engine::GltfExportInfo& info) {
  state.counters["file_MB"] = static_cast<double>(info.bytes) / 1e6;
  state.counters["targets"] = info.targets;
  state.counters["sparse"] = info.sparse_targets;
  state.counters["dense"] = info.dense_targets;
  state.counters["zero"] = info.zero_targets;
  state.counters["vertices"] = info.vertices;
  state.counters["frames"] = info.frames;
}

void BM_GltfWriteOneMinute(benchmark::State& state) {
  Bench& b = bench();
  if (!b.problem.empty()) return state.SkipWithError(b.problem.c_str());
  engine::GltfExportInfo info;
  for (auto _ : state)
    if (auto s = engine::writeGltf(b.dir / "take.glb", b.rig, b.weights, {}, &info); !s)
      return state.SkipWithError(s.text().c_str());
  countersOf(state, info);
}
BENCHMARK(BM_GltfWriteOneMinute)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime()->MeasureProcessCPUTime();

void BM_GltfSolveAndWriteOneMinute(benchmark::State& state) {
  Bench& b = bench();
  if (!b.problem.empty()) return state.SkipWithError(b.problem.c_str());
  engine::GltfExportInfo info;
  for (auto _ : state) {
    engine::TakeWeights weights;
    if (auto s = engine::solveTakeWeights(b.setup, b.project, *b.take, "performance.c3d", weights); !s)
      return state.SkipWithError(s.text().c_str());
    if (auto s = engine::writeGltf(b.dir / "take.glb", b.rig, weights, {}, &info); !s)
      return state.SkipWithError(s.text().c_str());
  }
  countersOf(state, info);
}
BENCHMARK(BM_GltfSolveAndWriteOneMinute)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_GltfRetargetEndToEnd(benchmark::State& state) {
  Bench& b = bench();
  if (!b.problem.empty()) return state.SkipWithError(b.problem.c_str());
  engine::GltfExportInfo info;
  for (auto _ : state) {
    engine::Project project;
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    engine::RegionRig rig;
    engine::TakeWeights weights;
    engine::Status status;
    const engine::Take* take = nullptr;
    if (!(status = engine::readProject(b.project_file, project)) ||
        !(status = engine::prepareRetarget(project, {}, cache, setup)) ||
        !(take = cache.get(project.takes.front(), status)) ||
        !(status = engine::solveTakeWeights(setup, project, *take, project.takes.front().string(), weights)) ||
        !(status = engine::loadRegionRig(project, setup.mode, rig)) ||
        !(status = engine::writeGltf(b.dir / "take.glb", rig, weights, {}, &info)))
      return state.SkipWithError(status.text().c_str());
  }
  countersOf(state, info);
}
BENCHMARK(BM_GltfRetargetEndToEnd)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

} // namespace

BENCHMARK_MAIN();
