// Mask painting benchmarks on a 1024 x 1024 mask with 4 regions: one frame's stroke update (10 dabs of radius 0.03
// UV, spacing 0.25) per mode, a whole stroke with its undo step, undo/redo of that step, and a paint-bucket fill.
// Run: ./bench/paint_bench (times are per iteration).
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/mask/mask_image.h"
#include "engine/paint/brush.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/paint_stroke.h"
#include "engine/paint/stroke_undo_scope.h"

namespace {

constexpr int kSize = 1024;
constexpr int kRegions = 4;
constexpr float kRadius = 0.03f;
constexpr float kSpacing = 0.25f;
constexpr int kDabsPerUpdate = 10;
constexpr float kUpdateLength = kDabsPerUpdate * kSpacing * kRadius; // 0.075 UV: a brisk pointer at 60 Hz
constexpr int kUpdatesPerRow = 10;
constexpr int kRows = 5;

// Region 0 everywhere, a vertical band of region 1: a typical half-painted mask.
engine::MaskImage benchMask() {
  engine::MaskImage mask(kSize, kSize, kRegions, 0.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      mask.at(x > kSize / 3 && x < kSize / 2 ? 1 : 0, x, y) = 1.0f;
  return mask;
}

engine::Brush benchBrush(engine::BrushMode mode) {
  engine::Brush brush;
  brush.mode = mode;
  brush.region = 2;
  brush.radius = kRadius;
  brush.strength = 0.6f;
  brush.hardness = 0.5f;
  brush.spacing = kSpacing;
  return brush;
}

// The pointer position at the end of update `i` of a stroke: rows 0.08 UV apart, left to right then back, so one
// stroke never crosses itself (every dab does real work).
engine::StrokeSample pointer(int i) {
  const int row = (i / kUpdatesPerRow) % kRows;
  const int step = i % kUpdatesPerRow;
  const float along = (row % 2 == 0 ? step : kUpdatesPerRow - step) * kUpdateLength;
  engine::StrokeSample s;
  s.uv = Eigen::Vector2f(0.1f + along, 0.85f - 0.08f * row);
  s.time = i / 60.0;
  return s;
}

// One frame of an ongoing stroke: the samples of one update, 10 dabs. The stroke restarts (untimed) after
// kRows * kUpdatesPerRow updates; about one update in ten also captures new 64x64 tiles.
void strokeUpdate(benchmark::State& state, engine::BrushMode mode) {
  engine::MaskImage mask = benchMask();
  engine::MaskPainter painter(&mask);
  engine::MaskUndoStack undo;
  std::optional<engine::StrokeUndoScope> stroke;
  int update = 0;
  for (auto _ : state) {
    if (!stroke || update == kRows * kUpdatesPerRow) {
      state.PauseTiming();
      if (stroke) stroke->cancelStroke(); // keep the mask the same for every stroke
      stroke.emplace(painter, &undo, benchBrush(mode));
      const engine::StrokeSample first = pointer(0);
      stroke->addSamples(std::span(&first, 1));
      update = 1;
      state.ResumeTiming();
    }
    // A new row starts with a jump; the pointer positions within a row are 0.075 UV apart.
    const engine::StrokeSample s = pointer(update);
    stroke->addSamples(std::span(&s, 1));
    benchmark::DoNotOptimize(mask.data.data());
    ++update;
  }
  state.counters["dabs"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kDabsPerUpdate, benchmark::Counter::kIsRate);
}

void BM_PaintUpdate(benchmark::State& state) {
  strokeUpdate(state, engine::BrushMode::kPaint);
}
void BM_EraseUpdate(benchmark::State& state) {
  strokeUpdate(state, engine::BrushMode::kErase);
}
void BM_SmoothUpdate(benchmark::State& state) {
  strokeUpdate(state, engine::BrushMode::kSmooth);
}

// A whole stroke, pointer down to pointer up: 10 updates of 10 dabs along one row, then the undo step is built and
// pushed. The stroke is undone (untimed) so every iteration paints the same texels.
void BM_StrokeWithUndo(benchmark::State& state) {
  engine::MaskImage mask = benchMask();
  engine::MaskPainter painter(&mask);
  engine::MaskUndoStack undo;
  for (auto _ : state) {
    {
      engine::StrokeUndoScope stroke(painter, &undo, benchBrush(engine::BrushMode::kPaint));
      for (int i = 0; i <= kUpdatesPerRow; ++i) {
        const engine::StrokeSample s = pointer(i);
        stroke.addSamples(std::span(&s, 1));
      }
      stroke.endStroke();
    }
    state.PauseTiming();
    undo.undo();
    undo.clear();
    state.ResumeTiming();
  }
}

// Undo plus redo of the stroke above (swapping its tiles twice).
void BM_UndoRedoStroke(benchmark::State& state) {
  engine::MaskImage mask = benchMask();
  engine::MaskPainter painter(&mask);
  engine::MaskUndoStack undo;
  std::vector<engine::StrokeSample> samples;
  for (int i = 0; i <= kUpdatesPerRow; ++i)
    samples.push_back(pointer(i));
  engine::paintStroke(painter, &undo, benchBrush(engine::BrushMode::kPaint), samples);
  for (auto _ : state) {
    undo.undo();
    undo.redo();
    benchmark::DoNotOptimize(mask.data.data());
  }
  state.counters["undo_KiB"] = static_cast<double>(undo.bytes()) / 1024.0;
}

// Paint bucket over the region-0 area (about 5/6 of the 1024 x 1024 texels), then cancelled (untimed).
void BM_FillBucket(benchmark::State& state) {
  engine::MaskImage mask = benchMask();
  engine::MaskPainter painter(&mask);
  engine::Brush brush = benchBrush(engine::BrushMode::kFill);
  brush.strength = 1.0f;
  engine::StrokeSample seed;
  seed.uv = Eigen::Vector2f(0.1f, 0.5f);
  for (auto _ : state) {
    engine::StrokeUndoScope stroke(painter, nullptr, brush);
    stroke.addSamples(std::span(&seed, 1));
    state.PauseTiming();
    stroke.cancelStroke();
    state.ResumeTiming();
  }
}

} // namespace

BENCHMARK(BM_PaintUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EraseUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SmoothUpdate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrokeWithUndo)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UndoRedoStroke)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FillBucket)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
