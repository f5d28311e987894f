// Engine benchmarks: the UV Voronoi region weights m_k(q) (85 markers, 2048x2048 masks, the ICT face UVs) and the
// localized blend of the ICT rig (26,719 vertices, 25 shapes, 4 regions). Without ../shared/data/ict-facekit both
// fall back to a synthetic rig of the same size. Run: ./bench/engine_bench (times are per iteration, in ms).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "engine/mask/marker_cells.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/uv_coverage.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "engine/solve/localized_blend.h"

namespace {

using engine::Mesh;

constexpr int kMaskSize = 2048;
constexpr int kMarkers = 85;
constexpr int kRegions = 4;

const char* const kIctShapes[] = {"browDown_L",    "browDown_R",   "browInnerUp_L", "browInnerUp_R", "browOuterUp_L",
                                  "browOuterUp_R", "cheekPuff_L",  "cheekPuff_R",   "cheekSquint_L", "cheekSquint_R",
                                  "noseSneer_L",   "noseSneer_R",  "eyeBlink_L",    "eyeBlink_R",    "eyeSquint_L",
                                  "eyeSquint_R",   "mouthSmile_L", "mouthSmile_R",  "mouthFrown_L",  "mouthFrown_R",
                                  "jawOpen",       "jawLeft",      "jawRight",      "mouthPucker",   "mouthFunnel"};

// A 163 x 163 vertex sheet (26,569 vertices) with a UV grid over [0,1] and 25 random dense shapes.
engine::Rig syntheticRig() {
  const int n = 163;
  engine::Rig rig;
  rig.neutral.V.resize(n * n, 3);
  rig.neutral.UV.resize(n * n, 2);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      rig.neutral.V.row(r * n + c) << c * 0.1f, r * 0.1f, std::sin(c * 0.05f) * std::cos(r * 0.05f);
      rig.neutral.UV.row(r * n + c) << c / float(n - 1), r / float(n - 1);
    }
  rig.neutral.F.resize(2 * (n - 1) * (n - 1), 3);
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const int i = r * n + c, t = 2 * (r * (n - 1) + c);
      rig.neutral.F.row(t) << i, i + 1, i + n + 1;
      rig.neutral.F.row(t + 1) << i, i + n + 1, i + n;
    }
  rig.neutral.FUV = rig.neutral.F;
  rig.neutral.face_material.assign(rig.neutral.F.rows(), -1);
  rig.paintable_faces.assign(rig.neutral.F.rows(), true);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> value(-1.0f, 1.0f);
  for (int s = 0; s < 25; ++s) {
    engine::RigShape shape{kIctShapes[s], Mesh::RowsX3f(n * n, 3)};
    for (int i = 0; i < shape.delta.size(); ++i)
      shape.delta.data()[i] = value(rng);
    rig.shapes.push_back(std::move(shape));
  }
  return rig;
}

// The ICT rig with its 25 shapes and M_Face as the mask layout, loaded once; or the synthetic rig.
const engine::Rig& benchRig() {
  static const engine::Rig rig = [] {
    const std::filesystem::path dir = std::filesystem::path(MOCAPBLEND_SHARED_DATA) / "ict-facekit";
    engine::RigDescription description{dir / "generic_neutral_mesh.obj", {}, {"M_Face"}};
    for (const char* name : kIctShapes)
      description.shapes.push_back({name, {dir / (std::string(name) + ".obj")}});
    engine::Rig loaded;
    if (const engine::Status s = engine::loadRig(description, loaded); !s) {
      std::fprintf(stderr, "engine_bench: %s; using a synthetic rig instead\n", s.text().c_str());
      return syntheticRig();
    }
    std::fprintf(stderr, "engine_bench: ICT rig, %d vertices, %d shapes\n", loaded.vertexCount(), loaded.shapeCount());
    return loaded;
  }();
  return rig;
}

// 85 markers at the UVs of random paintable face corners.
Mesh::RowsX2f benchMarkers(const engine::Rig& rig) {
  std::vector<int> faces;
  for (int t = 0; t < rig.neutral.faceCount(); ++t)
    if (rig.paintable_faces[static_cast<size_t>(t)]) faces.push_back(t);
  std::mt19937 rng(85);
  Mesh::RowsX2f uv(kMarkers, 2);
  for (int q = 0; q < kMarkers; ++q) {
    const int t = faces[rng() % faces.size()];
    uv.row(q) = rig.neutral.UV.row(rig.neutral.FUV(t, static_cast<int>(rng() % 3)));
  }
  return uv;
}

engine::MaskImage benchMasks(int size) {
  // Smooth overlapping blobs, like painted regions, normalized.
  engine::MaskImage masks(size, size, kRegions);
  for (int k = 0; k < kRegions; ++k)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const float u = masks.texelCenterU(x) - (k % 2 ? 0.7f : 0.3f),
                    v = masks.texelCenterV(y) - (k / 2 ? 0.7f : 0.3f);
        masks.at(k, x, y) = std::exp(-8.0f * (u * u + v * v));
      }
  masks.normalize();
  return masks;
}

const engine::MaskImage& masks2048() {
  static const engine::MaskImage masks = benchMasks(kMaskSize);
  return masks;
}

// [SECTION] Voronoi region weights

// Coverage of the paintable UV triangles at 2048^2: once per rig and resolution.
void BM_UvCoverage2048(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  for (auto _ : state) {
    engine::UvCoverage coverage = engine::uvCoverage(rig.neutral, rig.paintable_faces, kMaskSize, kMaskSize);
    benchmark::DoNotOptimize(coverage.covered.data());
  }
}
BENCHMARK(BM_UvCoverage2048)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Cells + means for 85 markers with the coverage cached: what it costs when the markers change.
void BM_MarkerRegionWeights85Markers2048(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  const engine::UvCoverage coverage = engine::uvCoverage(rig.neutral, rig.paintable_faces, kMaskSize, kMaskSize);
  const Mesh::RowsX2f uv = benchMarkers(rig);
  const engine::MaskImage& masks = masks2048();
  for (auto _ : state) {
    const engine::MarkerCells cells = engine::markerCells(coverage, uv);
    Eigen::MatrixXf m = engine::markerRegionWeights(cells, masks, uv);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_MarkerRegionWeights85Markers2048)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Means only, cells cached: what live painting costs per update.
void BM_MarkerRegionMeans85Markers2048(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  const engine::UvCoverage coverage = engine::uvCoverage(rig.neutral, rig.paintable_faces, kMaskSize, kMaskSize);
  const Mesh::RowsX2f uv = benchMarkers(rig);
  const engine::MarkerCells cells = engine::markerCells(coverage, uv);
  const engine::MaskImage& masks = masks2048();
  for (auto _ : state) {
    Eigen::MatrixXf m = engine::markerRegionWeights(cells, masks, uv);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_MarkerRegionMeans85Markers2048)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// Everything from scratch (coverage, cells, means).
void BM_MarkerRegionWeightsFromRig2048(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  const Mesh::RowsX2f uv = benchMarkers(rig);
  const engine::MaskImage& masks = masks2048();
  for (auto _ : state) {
    Eigen::MatrixXf m = engine::markerRegionWeights(rig, masks, uv);
    benchmark::DoNotOptimize(m.data());
  }
}
BENCHMARK(BM_MarkerRegionWeightsFromRig2048)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// [SECTION] Per-vertex weights and the localized blend

void BM_VertexRegionWeights2048(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  const engine::VertexMaskSampling sampling = engine::vertexMaskSampling(rig.neutral, rig.paintable_faces);
  for (auto _ : state) {
    Eigen::MatrixXf r = engine::vertexRegionWeights(sampling, masks2048());
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_VertexRegionWeights2048)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// One frame of the localized blend: 25 shapes, 4 regions, into a preallocated buffer. Arg = threads (0 = all).
void BM_LocalizedBlendFrame(benchmark::State& state) {
  const engine::Rig& rig = benchRig();
  const Eigen::MatrixXf r =
      engine::vertexRegionWeights(engine::vertexMaskSampling(rig.neutral, rig.paintable_faces), masks2048());
  engine::LocalizedBlend blend(rig, r, static_cast<int>(state.range(0)));
  Mesh::RowsX3f out(rig.vertexCount(), 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  Eigen::MatrixXf w(kRegions, rig.shapeCount());
  for (auto _ : state) {
    // New weights every frame, as during playback (filling 100 floats is noise next to the blend).
    for (int i = 0; i < w.size(); ++i)
      w.data()[i] = value(rng);
    blend.evaluate(w, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = rig.vertexCount();
  state.counters["shapes"] = rig.shapeCount();
}
BENCHMARK(BM_LocalizedBlendFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

} // namespace

BENCHMARK_MAIN();
