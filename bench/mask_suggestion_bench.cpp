// Suggested region masks (engine/mask_suggestion.h) on the ICT-FaceKit rig (tests/support/ict_fixture.h: 25
// expression shapes, the M_Face layout): the whole suggestion at 2048^2 for K = 4 and 6 (target: < 2 s), and its
// parts (the mirror plane; the labels rasterized and feathered). The rig is loaded once, outside the timings.
// Without ../shared/data/ict-facekit the cases are skipped. Run: ./bench/mask_suggestion_bench
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "engine/suggest/mask_suggestion.h"
#include "engine/suggest/mirror_plane.h"
#include "engine/suggest/region_label_masks.h"
#include "ict_fixture.h"

namespace {

struct IctScene {
  engine::Rig rig;
  engine::VertexMaskSampling sampling;
};

const IctScene* ict() {
  static std::unique_ptr<IctScene> scene = [] {
    auto s = std::make_unique<IctScene>();
    const auto dir = std::filesystem::path(MOCAPBLEND_SHARED_DATA) / "ict-facekit";
    if (const engine::Status status = engine::loadRig(test_support::ictRigDescription(dir), s->rig); !status) {
      std::fprintf(stderr, "mask_suggestion_bench: ICT skipped: %s\n", status.text().c_str());
      return std::unique_ptr<IctScene>();
    }
    s->sampling = engine::vertexMaskSampling(s->rig.neutral, s->rig.paintable_faces);
    return s;
  }();
  return scene.get();
}

void BM_SuggestMasksIct2048(benchmark::State& state) {
  const IctScene* s = ict();
  if (!s) {
    state.SkipWithError("ICT-FaceKit not available (see stderr)");
    return;
  }
  engine::MaskSuggestionOptions options;
  options.regions = static_cast<int>(state.range(0));
  options.width = options.height = 2048;
  engine::MaskSuggestion out;
  for (auto _ : state) {
    if (!engine::suggestMasks(s->rig, s->sampling, options, out)) state.SkipWithError("suggestMasks failed");
    benchmark::DoNotOptimize(out.masks.data.data());
  }
  state.counters["vertices"] = s->rig.vertexCount();
  state.counters["shapes"] = s->rig.shapeCount();
}

void BM_MirrorPlaneIct(benchmark::State& state) {
  const IctScene* s = ict();
  if (!s) {
    state.SkipWithError("ICT-FaceKit not available (see stderr)");
    return;
  }
  std::vector<int> ids;
  for (int v = 0; v < s->rig.vertexCount(); ++v)
    if (s->sampling.paintable[static_cast<size_t>(v)]) ids.push_back(v);
  for (auto _ : state) {
    const engine::MirrorPlane plane = engine::findMirrorPlane(s->rig.neutral.V, ids);
    benchmark::DoNotOptimize(plane.offset);
  }
  state.counters["paintable"] = static_cast<double>(ids.size());
}

// Rasterizing 6 regions' labels into 2048^2 and feathering them (the default feather, 0.08 of the layout).
void BM_RegionLabelMasksIct2048(benchmark::State& state) {
  const IctScene* s = ict();
  if (!s) {
    state.SkipWithError("ICT-FaceKit not available (see stderr)");
    return;
  }
  engine::MaskSuggestionOptions options;
  options.regions = 6;
  options.width = options.height = 64; // only the labels are used
  engine::MaskSuggestion suggestion;
  if (!engine::suggestMasks(s->rig, s->sampling, options, suggestion)) {
    state.SkipWithError("suggestMasks failed");
    return;
  }
  for (auto _ : state) {
    const engine::MaskImage masks = engine::regionLabelMasks(s->rig.neutral, s->rig.paintable_faces,
                                                             suggestion.vertex_region, 6, 2048, 2048, 0.08 * 2048);
    benchmark::DoNotOptimize(masks.data.data());
  }
}

} // namespace

BENCHMARK(BM_SuggestMasksIct2048)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MirrorPlaneIct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegionLabelMasksIct2048)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
