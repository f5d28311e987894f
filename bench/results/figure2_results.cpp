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

#include "engine/project/project.h"
#include "ict_one_sided_errors.h"
#include "ict_one_sided_project.h"
#include "plot_png.h"
#include "suggested_masks_project.h"

namespace {

namespace fs = std::filesystem;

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

  struct Row {
    std::string name;
    test_support::FaceErrors errors;
  };
  std::vector<Row> rows(2);
  rows[0].name = "global";
  rows[1].name = "localized";
  for (const auto& [row, mode] :
       {std::pair{&rows[0], engine::SolveMode::global}, std::pair{&rows[1], engine::SolveMode::localized}})
    if (const std::string problem = test_support::faceErrors(project, mode, fixture, row->errors); !problem.empty()) {
      std::fprintf(stderr, "%s\n", problem.c_str());
      return 1;
    }
  // the same localized solve with suggested masks instead of the hand-made left/right split
  for (const int K : {4, 6}) {
    engine::Project suggested; // at the hand split's resolution
    if (const std::string problem =
            test_support::withSuggestedMasks(project, rig, K, 256, out / ("suggested-" + std::to_string(K)), suggested);
        !problem.empty()) {
      std::fprintf(stderr, "%s\n", problem.c_str());
      return 1;
    }
    rows.push_back({"suggested K=" + std::to_string(K), {}});
    if (const std::string problem =
            test_support::faceErrors(suggested, engine::SolveMode::localized, fixture, rows.back().errors);
        !problem.empty()) {
      std::fprintf(stderr, "%s\n", problem.c_str());
      return 1;
    }
  }

  std::printf("ICT rig, %d shapes merged from L/R pairs, %zu face markers; performance posed by the split shapes\n",
              rig.shapeCount(), fixture.face.size());
  // each pose is a step: the smoothed solve (smoothing 1) takes a few frames to reach it, so the held frames are
  // the segment's after its first three; the first frames after a step are reported apart
  std::printf("%-34s  %-14s  %14s  %14s  %22s\n", "frames (held)", "solve", "mean error mm", "max error mm",
              "max in the step frames");
  const struct {
    const char* name;
    int first, last;
  } segments[] = {{"0-19: left wink (eyeBlink_L 0.9)", 0, 19},
                  {"20-39: right half smile (0.7)", 20, 39},
                  {"40-59: wink + smile + right brow", 40, 59}};
  for (const auto& s : segments)
    for (const Row& row : rows)
      std::printf("%-34s  %-14s  %14.3f  %14.3f  %22.3f\n", s.name, row.name.c_str(),
                  row.errors.mean(s.first + 3, s.last), row.errors.largest(s.first + 3, s.last),
                  row.errors.largest(s.first, s.first + 2));
  const int frames = static_cast<int>(fixture.performance_weights.cols());
  for (const Row& row : rows)
    std::printf("%-14s whole take: mean error %.4f mm, marker fit %.3f mm\n", row.name.c_str(),
                row.errors.mean(0, frames - 1), row.errors.weights.summary.mean_fit_rms);

  plot::Canvas canvas(1000, 340);
  plot::Chart chart;
  chart.title = "Figure 2 on the ICT rig: vertex error against the ground truth";
  chart.x_label = "frame";
  chart.y_label = "mean vertex error (mm)";
  const auto& global = rows[0].errors.mean_mm;
  chart.y_max = std::ceil(*std::max_element(global.begin(), global.end()) * 12.0) / 10.0;
  chart.series.push_back({"global (symmetric shapes, one weight each)", global, plot::kPalette[1]});
  chart.series.push_back({"localized (left/right masks)", rows[1].errors.mean_mm, plot::kPalette[0]});
  chart.series.push_back({"localized (suggested masks, K = 4)", rows[2].errors.mean_mm, plot::kPalette[2]});
  chart.draw(canvas, 0, 0, 1000, 340);
  canvas.writePng((out / "figure2_vertex_error.png").string());
  return 0;
}
