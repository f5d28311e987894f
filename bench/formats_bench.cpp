// Benchmarks of the non-glTF exports on an ICT-sized solve held in memory: a one-minute, 120 fps take (7,200 frames)
// with 4 regions x 25 shapes (100 curves, the ICT FaceKit subset of ../shared/data), smooth synthetic weights with
// silent stretches like a real performance. Measures the writers alone (the solve is the retarget benchmark's):
// - BM_AnimWrite / BM_AnimWriteReduced: the Maya .anim, every key / --tolerance 0.001 (counter: kept ratio);
// - BM_JsonWrite / BM_JsonWriteReduced: the weights JSON;
// - BM_LiveLinkWrite: the Live Link Face CSV (name matching included, no rig: plain region means);
// - BM_ReduceKeys: reduceKeys() on the 100 curves (counter: kept ratio).
// Counters: file_MB. Time is wall-clock on a shared machine: report it with the load.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/export/livelink_csv_writer.h"
#include "engine/export/livelink_mapping.h"
#include "engine/export/maya_anim_writer.h"
#include "engine/export/region_shape_targets.h"
#include "engine/export/weights_json_writer.h"
#include "engine/solve/take_weights.h"

namespace {

namespace fs = std::filesystem;

const engine::TakeWeights& oneMinute() {
  static const engine::TakeWeights weights = [] {
    engine::TakeWeights w;
    w.rate = 120.0;
    w.first_frame = 1;
    w.region_names = {"left_upper", "right_upper", "left_lower", "right_lower"};
    w.shape_names = {"browDown_L",    "browDown_R",   "browInnerUp_L", "browInnerUp_R", "browOuterUp_L",
                     "browOuterUp_R", "cheekPuff_L",  "cheekPuff_R",   "cheekSquint_L", "cheekSquint_R",
                     "eyeBlink_L",    "eyeBlink_R",   "eyeSquint_L",   "eyeSquint_R",   "jawLeft",
                     "jawOpen",       "jawRight",     "mouthFrown_L",  "mouthFrown_R",  "mouthFunnel",
                     "mouthPucker",   "mouthSmile_L", "mouthSmile_R",  "noseSneer_L",   "noseSneer_R"};
    const int rows = w.regionCount() * w.shapeCount(), frames = 7200;
    w.W.resize(rows, frames);
    for (int r = 0; r < rows; ++r)
      for (int j = 0; j < frames; ++j) {
        // expressions of a second or two, silent in between, with a little solver jitter
        const double phase = std::sin(0.004 * (r % 7 + 1) * j + r);
        w.W(r, j) = phase > 0.3 ? (phase - 0.3) / 0.7 + 1e-4 * std::sin(1.7 * j) : 0.0;
      }
    w.summary.frames = frames;
    return w;
  }();
  return weights;
}

fs::path scratch(const char* name) {
  return fs::temp_directory_path() / name;
}

void fileCounter(benchmark::State& state, const fs::path& path) {
  state.counters["file_MB"] = static_cast<double>(fs::file_size(path)) / 1e6;
  fs::remove(path);
}

void animWrite(benchmark::State& state, std::optional<double> tolerance) {
  const auto& w = oneMinute();
  const auto targets = engine::allRegionShapeTargets(w.region_names, w.shape_names, false);
  const fs::path path = scratch("mocapblend_formats_bench.anim");
  engine::MayaAnimOptions options;
  options.tolerance = tolerance;
  engine::KeyCount keys;
  for (auto _ : state)
    if (!engine::writeMayaAnim(path, w, targets, options, &keys)) state.SkipWithError("write failed");
  state.counters["kept_ratio"] = keys.ratio();
  fileCounter(state, path);
}
void BM_AnimWrite(benchmark::State& state) {
  animWrite(state, std::nullopt);
}
void BM_AnimWriteReduced(benchmark::State& state) {
  animWrite(state, 0.001);
}

void jsonWrite(benchmark::State& state, std::optional<double> tolerance) {
  const fs::path path = scratch("mocapblend_formats_bench.json");
  for (auto _ : state)
    if (!engine::writeWeightsJson(path, oneMinute(), tolerance)) state.SkipWithError("write failed");
  fileCounter(state, path);
}
void BM_JsonWrite(benchmark::State& state) {
  jsonWrite(state, std::nullopt);
}
void BM_JsonWriteReduced(benchmark::State& state) {
  jsonWrite(state, 0.001);
}

void BM_LiveLinkWrite(benchmark::State& state) {
  const fs::path path = scratch("mocapblend_formats_bench.csv");
  for (auto _ : state) {
    const auto mapping = engine::liveLinkMapping(oneMinute(), nullptr);
    if (!engine::writeLiveLinkCsv(path, oneMinute(), mapping)) state.SkipWithError("write failed");
  }
  fileCounter(state, path);
}

void BM_ReduceKeys(benchmark::State& state) {
  const auto& w = oneMinute();
  std::vector<std::vector<double>> curves(static_cast<size_t>(w.W.rows()));
  for (Eigen::Index r = 0; r < w.W.rows(); ++r)
    for (Eigen::Index j = 0; j < w.W.cols(); ++j)
      curves[static_cast<size_t>(r)].push_back(w.W(r, j));
  long kept = 0, total = 0;
  for (auto _ : state) {
    kept = total = 0;
    for (const auto& c : curves) {
      kept += static_cast<long>(engine::reduceKeys(c, 0.001).size());
      total += static_cast<long>(c.size());
    }
  }
  state.counters["kept_ratio"] = static_cast<double>(kept) / static_cast<double>(total);
}

} // namespace

BENCHMARK(BM_AnimWrite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnimWriteReduced)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JsonWrite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JsonWriteReduced)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LiveLinkWrite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReduceKeys)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
