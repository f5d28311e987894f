// Studio live feedback: from one stroke sample (a dab) to the re-solved face of the current frame, the path the
// studio runs while painting (studio_live.cpp):
//   paint the dab (MaskPainter through a StrokeUndoScope)
//   -> update r_k(v) and m_k(q) over the dab's dirty texels (LiveMaskWeights; "FullRecompute" variants re-read the
//      whole masks with vertexRegionWeights + markerRegionWeights instead)
//   -> recompute the region influence from the new r_k(v) and the shapes each region solves (ShapeMotion)
//   -> re-solve the current frame with the new m_k(q) (FrameResolve: set-up of the per-region G_k, then the solve)
//   -> re-blend: "Gpu" = the row-major r_k(v) buffer the GPU blend uploads (what the studio does);
//      "CpuBlend" = LocalizedBlend::setRegionWeights + evaluate on the CPU.
// On the bundled sample (its project, take and 1024^2 masks) and on the ICT rig (26,719 vertices, 25 shapes, 85
// markers, 4 regions, 1024^2 masks; a basis made from the rig's own shapes at the marker vertices). Target: < 16 ms.
// Without ../shared/data/ict-facekit the ICT cases are skipped. Run: ./bench/studio_feedback_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "engine/mask/live_mask_weights.h"
#include "engine/mask/marker_cells.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/mask_set.h"
#include "engine/mask/region_influence.h"
#include "engine/mask/uv_coverage.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/paint/mask_painter.h"
#include "engine/paint/mask_undo_stack.h"
#include "engine/paint/stroke_undo_scope.h"
#include "engine/project/mesh_ray_cast.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/sample/sample_project.h"
#include "engine/solve/frame_resolve.h"
#include "engine/solve/frame_targets.h"
#include "engine/solve/localized_blend.h"
#include "engine/solve/retarget.h"

namespace {

using engine::Mesh;

constexpr int kMaskSize = 1024;

// Everything the feedback path reads, built once per rig.
struct Scene {
  std::string name;
  engine::Rig rig;
  engine::MaskImage masks;
  Mesh::RowsX2f marker_uv;
  engine::VertexMaskSampling sampling;
  engine::MarkerCells cells;
  Eigen::MatrixXd S; // 3*#markers by (#shapes+1), mm
  solver::Settings settings;
  Eigen::VectorXd target; // 3*#markers, the current frame
  std::vector<std::uint8_t> present;
  Eigen::VectorXd previous;  // (#shapes*#regions) the previous frame's weights
  Eigen::Vector2f uv_centre; // the stroke circles around it, on the paintable layout
  float uv_radius = 0.1f;
};

// The bundled sample project, its performance take at frame 200 (a one-sided expression).
std::unique_ptr<Scene> sampleScene() {
  auto scene = std::make_unique<Scene>();
  scene->name = "sample";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mocapblend_feedback_bench";
  engine::SampleProjectSummary summary;
  engine::Project project;
  engine::MaskSet masks;
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  engine::Status status = engine::writeSampleProject(dir, &summary);
  if (status) status = engine::readProject(summary.project, project);
  if (status) status = engine::loadRig(project.rig, scene->rig);
  if (status) status = engine::loadMaskSet(project.masks, masks);
  if (status) status = engine::prepareRetarget(project, {}, cache, setup);
  const engine::Take* take = status ? cache.get(project.takes.back(), status) : nullptr;
  engine::FrameTargets targets;
  if (take != nullptr) status = engine::frameTargets(setup, *take, project.takes.back().string(), targets);
  if (!status || take == nullptr) {
    std::fprintf(stderr, "studio_feedback_bench: sample: %s\n", status.text().c_str());
    return nullptr;
  }
  scene->masks = masks.image;
  scene->marker_uv.resize(static_cast<Eigen::Index>(project.face_markers.size()), 2);
  for (size_t q = 0; q < project.face_markers.size(); ++q)
    scene->marker_uv.row(static_cast<Eigen::Index>(q)) =
        project.marker_uv.at(project.face_markers[q]).cast<float>().transpose();
  scene->S = setup.S;
  scene->settings = setup.settings;
  targets.frame(200, scene->target, scene->present);
  scene->previous = Eigen::VectorXd::Zero(setup.shapeCount() * setup.regionCount());
  scene->uv_centre = Eigen::Vector2f(0.5f, 0.45f);
  scene->uv_radius = 0.15f;
  std::fprintf(stderr, "studio_feedback_bench: sample, %d vertices, %d shapes, %d markers, %d regions, %dx%d masks\n",
               scene->rig.vertexCount(), scene->rig.shapeCount(), setup.markerCount(), setup.regionCount(),
               scene->masks.width, scene->masks.height);
  return scene;
}

const char* const kIctShapes[] = {"browDown_L",    "browDown_R",   "browInnerUp_L", "browInnerUp_R", "browOuterUp_L",
                                  "browOuterUp_R", "cheekPuff_L",  "cheekPuff_R",   "cheekSquint_L", "cheekSquint_R",
                                  "noseSneer_L",   "noseSneer_R",  "eyeBlink_L",    "eyeBlink_R",    "eyeSquint_L",
                                  "eyeSquint_R",   "mouthSmile_L", "mouthSmile_R",  "mouthFrown_L",  "mouthFrown_R",
                                  "jawOpen",       "jawLeft",      "jawRight",      "mouthPucker",   "mouthFunnel"};

// The ICT rig with 85 markers at paintable vertices; the basis is the rig's own shapes at those vertices (mm), the
// target a mix of three of them plus 0.2 mm noise.
std::unique_ptr<Scene> ictScene() {
  const std::filesystem::path dir = std::filesystem::path(MOCAPBLEND_SHARED_DATA) / "ict-facekit";
  auto scene = std::make_unique<Scene>();
  scene->name = "ict";
  engine::RigDescription description{dir / "generic_neutral_mesh.obj", {}, {"M_Face"}};
  for (const char* shape : kIctShapes)
    description.shapes.push_back({shape, {dir / (std::string(shape) + ".obj")}});
  if (const engine::Status s = engine::loadRig(description, scene->rig); !s) {
    std::fprintf(stderr, "studio_feedback_bench: ICT skipped: %s\n", s.text().c_str());
    return nullptr;
  }
  const engine::Rig& rig = scene->rig;
  const Mesh& mesh = rig.neutral;
  constexpr int kMarkers = 85, kRegions = 4;
  std::vector<int> faces;
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (rig.paintable_faces[static_cast<size_t>(f)]) faces.push_back(f);
  std::mt19937 rng(85);
  std::vector<int> vertex(kMarkers);
  scene->marker_uv.resize(kMarkers, 2);
  Eigen::Vector2f lo(1, 1), hi(0, 0);
  for (int q = 0; q < kMarkers; ++q) {
    const int f = faces[rng() % faces.size()], c = static_cast<int>(rng() % 3);
    vertex[q] = mesh.F(f, c);
    scene->marker_uv.row(q) = mesh.UV.row(mesh.FUV(f, c));
    lo = lo.cwiseMin(scene->marker_uv.row(q).transpose());
    hi = hi.cwiseMax(scene->marker_uv.row(q).transpose());
  }
  scene->uv_centre = 0.5f * (lo + hi);
  scene->uv_radius = 0.2f * (hi - lo).minCoeff();
  // 4 soft regions: left/right times upper/lower around the markers' centre.
  scene->masks = engine::MaskImage(kMaskSize, kMaskSize, kRegions);
  for (int y = 0; y < kMaskSize; ++y)
    for (int x = 0; x < kMaskSize; ++x) {
      const float u = scene->masks.texelCenterU(x) - scene->uv_centre.x(),
                  v = scene->masks.texelCenterV(y) - scene->uv_centre.y();
      const float s = 1.0f / (1.0f + std::exp(-u * 60.0f)), t = 1.0f / (1.0f + std::exp(-v * 60.0f));
      scene->masks.at(0, x, y) = s * t, scene->masks.at(1, x, y) = (1 - s) * t;
      scene->masks.at(2, x, y) = s * (1 - t), scene->masks.at(3, x, y) = (1 - s) * (1 - t);
    }
  scene->masks.normalize();
  const int shapes = rig.shapeCount();
  scene->S.resize(3 * kMarkers, shapes + 1);
  for (int q = 0; q < kMarkers; ++q)
    for (int a = 0; a < 3; ++a) {
      const double neutral = 10.0 * mesh.V(vertex[q], a); // cm -> mm
      scene->S(3 * q + a, 0) = neutral;
      for (int i = 0; i < shapes; ++i)
        scene->S(3 * q + a, i + 1) = neutral + 10.0 * rig.shapes[i].delta(vertex[q], a);
    }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(shapes + 1);
  w[0] = 0.3, w[13] = 0.4, w[17] = 0.2, w[21] = 0.1; // neutral, eyeBlink_L, mouthSmile_R, jawOpen
  std::normal_distribution<double> noise(0.0, 0.2);
  scene->target = scene->S * w;
  for (Eigen::Index i = 0; i < scene->target.size(); ++i)
    scene->target[i] += noise(rng);
  scene->present.assign(kMarkers, 1);
  scene->previous = Eigen::VectorXd::Zero(shapes * kRegions);
  std::fprintf(stderr, "studio_feedback_bench: ICT rig, %d vertices, %d triangles, %d shapes, %d markers\n",
               rig.vertexCount(), mesh.faceCount(), shapes, kMarkers);
  return scene;
}

Scene* scene(const std::string& name) {
  static std::unique_ptr<Scene> sample = sampleScene(), ict = ictScene();
  Scene* s = name == "ict" ? ict.get() : sample.get();
  if (s != nullptr && s->cells.width == 0) {
    s->sampling = engine::vertexMaskSampling(s->rig.neutral, s->rig.paintable_faces);
    const engine::UvCoverage coverage =
        engine::uvCoverage(s->rig.neutral, s->rig.paintable_faces, s->masks.width, s->masks.height);
    s->cells = engine::markerCells(coverage, s->marker_uv);
  }
  return s;
}

enum class Weights { kIncremental, kFullRecompute };
enum class Blend { kGpu, kCpu };

// One iteration = one dab of a stroke circling the layout, then everything the face needs to show it.
void feedback(benchmark::State& state, const std::string& name, Weights weights, Blend blend) {
  Scene* s = scene(name);
  if (s == nullptr) {
    state.SkipWithError("scene not available (see stderr)");
    return;
  }
  engine::MaskImage masks = s->masks; // painted by the benchmark
  engine::MaskPainter painter(&masks);
  engine::MaskUndoStack undo;
  engine::LiveMaskWeights live;
  live.reset(s->sampling, s->cells, masks, s->marker_uv);
  engine::FrameResolve resolve;
  if (const std::string p = resolve.setup(s->S, live.markerWeights().cast<double>(), s->settings); !p.empty()) {
    state.SkipWithError(p.c_str());
    return;
  }
  engine::LocalizedBlend cpu_blend(s->rig, live.vertexWeights());
  const engine::ShapeMotion motion(s->rig, s->sampling.paintable); // once per rig, as the studio does on load
  std::vector<std::string> shape_names;
  for (const auto& shape : s->rig.shapes)
    shape_names.push_back(shape.name);
  Mesh::RowsX3f positions(s->rig.vertexCount(), 3);
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> gpu_regions;
  engine::Brush brush;
  brush.region = 0;
  brush.radius = 0.03f;
  brush.strength = 0.8f;
  std::unique_ptr<engine::StrokeUndoScope> stroke;
  Eigen::MatrixXd W;
  Eigen::MatrixXf r, m;
  long dab = 0;
  for (auto _ : state) {
    if (dab % 256 == 0) {
      // A new stroke now and then, as an artist would: the undo step is committed outside the timing.
      state.PauseTiming();
      if (stroke) stroke->endStroke();
      stroke = std::make_unique<engine::StrokeUndoScope>(painter, &undo, brush);
      brush.region = (brush.region + 1) % masks.regions;
      state.ResumeTiming();
    }
    const float angle = 0.05f * static_cast<float>(dab++);
    engine::StrokeSample sample;
    sample.uv = s->uv_centre + s->uv_radius * Eigen::Vector2f(std::cos(angle), std::sin(angle));
    sample.time = 0.016 * static_cast<double>(dab);
    stroke->addSamples({&sample, 1});
    const engine::TexelRect dirty = painter.takeDirtyRect();
    const Eigen::MatrixXf* vertex = nullptr;
    const Eigen::MatrixXf* marker = nullptr;
    if (weights == Weights::kIncremental) {
      live.update(masks, dirty);
      vertex = &live.vertexWeights(), marker = &live.markerWeights();
    } else {
      r = engine::vertexRegionWeights(s->sampling, masks);
      m = engine::markerRegionWeights(s->cells, masks, s->marker_uv);
      vertex = &r, marker = &m;
    }
    const solver::ShapeMask solved = engine::solvedShapes(motion.influence(*vertex), 0.05, {}, shape_names);
    resolve.setMarkerWeights(marker->cast<double>(), solved);
    resolve.solve(s->target, s->present.data(), &s->previous, W);
    if (blend == Blend::kGpu) {
      gpu_regions = *vertex; // the buffer GlRenderer::setRegionWeights uploads
      benchmark::DoNotOptimize(gpu_regions.data());
    } else {
      cpu_blend.setRegionWeights(*vertex);
      cpu_blend.evaluate(W.transpose().cast<float>(), positions);
      benchmark::DoNotOptimize(positions.data());
    }
    benchmark::DoNotOptimize(W.data());
    benchmark::ClobberMemory();
  }
  if (stroke) stroke->endStroke();
  state.counters["vertices"] = s->rig.vertexCount();
  state.counters["markers"] = static_cast<double>(s->marker_uv.rows());
  state.counters["mask"] = masks.width;
}

void BM_FeedbackSampleGpu(benchmark::State& st) {
  feedback(st, "sample", Weights::kIncremental, Blend::kGpu);
}
void BM_FeedbackSampleCpuBlend(benchmark::State& st) {
  feedback(st, "sample", Weights::kIncremental, Blend::kCpu);
}
void BM_FeedbackSampleFullRecompute(benchmark::State& st) {
  feedback(st, "sample", Weights::kFullRecompute, Blend::kGpu);
}
void BM_FeedbackIctGpu(benchmark::State& st) {
  feedback(st, "ict", Weights::kIncremental, Blend::kGpu);
}
void BM_FeedbackIctCpuBlend(benchmark::State& st) {
  feedback(st, "ict", Weights::kIncremental, Blend::kCpu);
}
void BM_FeedbackIctFullRecompute(benchmark::State& st) {
  feedback(st, "ict", Weights::kFullRecompute, Blend::kGpu);
}

// The region influence table of the ICT rig (25 shapes) with 4 regions at 2048^2: sampling the masks at every
// vertex, then I(k, i) and the shapes each region solves. Target: < 50 ms. (ShapeMotion, |delta_i(v)| per paintable
// vertex, is built once per rig and timed apart.)
void BM_RegionInfluenceIct2048(benchmark::State& state) {
  Scene* s = scene("ict");
  if (s == nullptr) {
    state.SkipWithError("scene not available (see stderr)");
    return;
  }
  engine::MaskImage masks(2048, 2048, 4);
  for (int y = 0; y < 2048; ++y)
    for (int x = 0; x < 2048; ++x) {
      const float u = masks.texelCenterU(x) - s->uv_centre.x(), v = masks.texelCenterV(y) - s->uv_centre.y();
      const float a = 1.0f / (1.0f + std::exp(-u * 60.0f)), b = 1.0f / (1.0f + std::exp(-v * 60.0f));
      masks.at(0, x, y) = a * b, masks.at(1, x, y) = (1 - a) * b;
      masks.at(2, x, y) = a * (1 - b), masks.at(3, x, y) = (1 - a) * (1 - b);
    }
  const engine::ShapeMotion motion(s->rig, s->sampling.paintable);
  std::vector<std::string> shape_names;
  for (const auto& shape : s->rig.shapes)
    shape_names.push_back(shape.name);
  for (auto _ : state) {
    const Eigen::MatrixXf r = engine::vertexRegionWeights(s->sampling, masks);
    const solver::ShapeMask solved = engine::solvedShapes(motion.influence(r), 0.05, {}, shape_names);
    benchmark::DoNotOptimize(solved.data());
  }
  state.counters["vertices"] = s->rig.vertexCount();
  state.counters["shapes"] = s->rig.shapeCount();
}
void BM_ShapeMotionIct(benchmark::State& state) {
  Scene* s = scene("ict");
  if (s == nullptr) {
    state.SkipWithError("scene not available (see stderr)");
    return;
  }
  for (auto _ : state) {
    const engine::ShapeMotion motion(s->rig, s->sampling.paintable);
    benchmark::DoNotOptimize(&motion);
  }
}

BENCHMARK(BM_RegionInfluenceIct2048)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShapeMotionIct)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackSampleGpu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackSampleCpuBlend)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackSampleFullRecompute)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackIctGpu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackIctCpuBlend)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeedbackIctFullRecompute)->Unit(benchmark::kMillisecond);

// The ray cast that turns a 3D-view click into a UV (per mouse event while painting on the mesh).
void rayCast(benchmark::State& state, const std::string& name) {
  Scene* s = scene(name);
  if (s == nullptr) {
    state.SkipWithError("scene not available (see stderr)");
    return;
  }
  const Mesh& mesh = s->rig.neutral;
  engine::MeshRayCast cast;
  cast.build(mesh.V, mesh.F);
  const Eigen::Vector3f lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(0.2f, 0.8f);
  long hits = 0, rays = 0;
  for (auto _ : state) {
    // From in front of the face towards a random point of its box, like clicks on the head.
    const Eigen::Vector3f aim(lo.x() + unit(rng) * (hi.x() - lo.x()), lo.y() + unit(rng) * (hi.y() - lo.y()),
                              0.5f * (lo.z() + hi.z()));
    const Eigen::Vector3f origin(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), hi.z() + 3.0f * (hi - lo).norm());
    const engine::RayHit hit = cast.cast(origin, aim - origin);
    hits += hit.hit() ? 1 : 0;
    ++rays;
    benchmark::DoNotOptimize(hit);
  }
  state.counters["triangles"] = mesh.faceCount();
  state.counters["hit_fraction"] = rays ? static_cast<double>(hits) / rays : 0.0;
}
void BM_RayCastSample(benchmark::State& st) {
  rayCast(st, "sample");
}
void BM_RayCastIct(benchmark::State& st) {
  rayCast(st, "ict");
}
BENCHMARK(BM_RayCastSample)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayCastIct)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
