// The paper's Figure 2 on the real ICT rig (docs/RESULTS.md): a rig whose shapes are symmetric (merged from the
// upstream L/R pairs) against a performance posed by the split shapes (a left wink, a right half smile, then both
// with a right brow raise). Global and localized weights are solved from the markers; the face each gives is
// compared with the ground truth at every vertex of the paintable face, in mm.
//
//   figure2_results OUT_DIR
//
// Prints the error table and writes OUT_DIR/figure2_vertex_error.png; OUT_DIR/project/ is the project (open it in
// the studio to see the same frames side by side).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/localized_blend.h"
#include "engine/project.h"
#include "engine/region_rig.h"
#include "engine/retarget.h"
#include "engine/take_weights.h"
#include "ict_one_sided_project.h"
#include "plot_png.h"

namespace {

namespace fs = std::filesystem;

struct Errors {
  std::vector<double> mean_mm, max_mm; // per frame, over the paintable vertices
};

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: figure2_results OUT_DIR\n");
    return 2;
  }
  const fs::path out = fs::absolute(argv[1]);
  const fs::path ict = fs::path(MOCAPBLEND_SHARED_DATA) / "ict-facekit";
  test_support::IctOneSidedProject fixture;
  if (const std::string problem = test_support::writeIctOneSidedProject(out / "project", ict, fixture);
      !problem.empty()) {
    std::fprintf(stderr, "figure2_results: %s\n", problem.c_str());
    return 1;
  }
  engine::Project project;
  if (auto s = engine::readProject(fixture.project_file, project); !s) {
    std::fprintf(stderr, "%s\n", s.text().c_str());
    return 1;
  }
  const engine::Rig& rig = fixture.rig;
  const int V = rig.vertexCount(), frames = static_cast<int>(fixture.performance_weights.cols());
  std::vector<bool> paintable(static_cast<size_t>(V), false);
  for (int f = 0; f < rig.neutral.faceCount(); ++f)
    if (rig.paintable_faces[static_cast<size_t>(f)])
      for (int c = 0; c < 3; ++c)
        paintable[static_cast<size_t>(rig.neutral.F(f, c))] = true;

  // the ground-truth face of every frame
  std::vector<engine::Mesh::RowsX3f> truth(static_cast<size_t>(frames), rig.neutral.V);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < fixture.halves.shapeCount(); ++j)
      truth[static_cast<size_t>(f)] +=
          static_cast<float>(fixture.performance_weights(j, f)) * fixture.halves.shapes[static_cast<size_t>(j)].delta;

  const auto solve = [&](engine::SolveMode mode, Errors& errors, engine::TakeWeights& weights) -> bool {
    engine::TakeCache cache;
    engine::RetargetSetup setup;
    engine::RetargetOverrides overrides;
    overrides.mode = mode;
    engine::Status status = engine::prepareRetarget(project, overrides, cache, setup);
    const engine::Take* take = status ? cache.get(project.takes[0], status) : nullptr;
    if (take) status = engine::solveTakeWeights(setup, project, *take, project.takes[0].string(), weights);
    engine::RegionRig region_rig;
    if (status) status = engine::loadRegionRig(project, mode, region_rig);
    if (!status) {
      std::fprintf(stderr, "%s\n", status.text().c_str());
      return false;
    }
    engine::LocalizedBlend blend(region_rig.rig, region_rig.region_weights, 1);
    engine::Mesh::RowsX3f face(V, 3);
    for (int f = 0; f < frames; ++f) {
      Eigen::MatrixXf w(weights.regionCount(), weights.shapeCount());
      for (int k = 0; k < weights.regionCount(); ++k)
        for (int i = 0; i < weights.shapeCount(); ++i)
          w(k, i) = static_cast<float>(weights.weight(k, i, f));
      blend.evaluate(w, face);
      double sum = 0.0, largest = 0.0;
      int count = 0;
      for (int v = 0; v < V; ++v) {
        if (!paintable[static_cast<size_t>(v)]) continue;
        const double e = 10.0 * (face.row(v) - truth[static_cast<size_t>(f)].row(v)).norm(); // cm -> mm
        sum += e, ++count;
        largest = std::max(largest, e);
      }
      errors.mean_mm.push_back(sum / count);
      errors.max_mm.push_back(largest);
    }
    return true;
  };
  Errors global, localized;
  engine::TakeWeights global_weights, localized_weights;
  if (!solve(engine::SolveMode::global, global, global_weights) ||
      !solve(engine::SolveMode::localized, localized, localized_weights))
    return 1;

  const auto segment_mean = [](const std::vector<double>& v, int first, int last) {
    double sum = 0.0;
    for (int f = first; f <= last; ++f)
      sum += v[static_cast<size_t>(f)];
    return sum / (last - first + 1);
  };
  const auto segment_max = [](const std::vector<double>& v, int first, int last) {
    return *std::max_element(v.begin() + first, v.begin() + last + 1);
  };
  std::printf("ICT rig, %d shapes merged from L/R pairs, %zu face markers; performance posed by the split shapes\n",
              rig.shapeCount(), fixture.face.size());
  // each pose is a step: the smoothed solve (smoothing 1) takes a few frames to reach it, so the held frames are
  // the segment's after its first three; the first frames after a step are reported apart
  std::printf("%-34s  %-10s  %14s  %14s  %22s\n", "frames (held)", "solve", "mean error mm", "max error mm",
              "max in the step frames");
  const struct {
    const char* name;
    int first, last;
  } segments[] = {{"0-19: left wink (eyeBlink_L 0.9)", 0, 19},
                  {"20-39: right half smile (0.7)", 20, 39},
                  {"40-59: wink + smile + right brow", 40, 59}};
  for (const auto& s : segments)
    for (const auto& [name, e] : {std::pair<const char*, const Errors*>{"global", &global}, {"localized", &localized}})
      std::printf("%-34s  %-10s  %14.3f  %14.3f  %22.3f\n", s.name, name, segment_mean(e->mean_mm, s.first + 3, s.last),
                  segment_max(e->max_mm, s.first + 3, s.last), segment_max(e->max_mm, s.first, s.first + 2));
  std::printf("localized fit %.3f mm, global fit %.3f mm (marker residual)\n", localized_weights.summary.mean_fit_rms,
              global_weights.summary.mean_fit_rms);

  plot::Canvas canvas(1000, 340);
  plot::Chart chart;
  chart.title = "Figure 2 on the ICT rig: vertex error against the ground truth";
  chart.x_label = "frame";
  chart.y_label = "mean vertex error (mm)";
  chart.y_max = std::ceil(*std::max_element(global.mean_mm.begin(), global.mean_mm.end()) * 12.0) / 10.0;
  chart.series.push_back({"global (symmetric shapes, one weight each)", global.mean_mm, plot::kPalette[1]});
  chart.series.push_back({"localized (left/right masks)", localized.mean_mm, plot::kPalette[0]});
  chart.draw(canvas, 0, 0, 1000, 340);
  canvas.writePng((out / "figure2_vertex_error.png").string());
  return 0;
}
