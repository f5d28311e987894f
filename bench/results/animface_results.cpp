// The AnimFace figures of docs/RESULTS.md: the four range-of-motion takes retargeted onto the ICT rig (merged L/R
// shapes, quadrant masks), global against localized, before and after region influence (min_influence) and
// scale-free regularization, with the numbers printed and the curves drawn as PNGs.
//
//   animface_results OUT_DIR [--sweep]
//
// OUT_DIR receives project/ (the project, set up with the CLI as a new user would) and the PNGs. --sweep prints the
// jitter and held-peak loss of a grid of damping and smoothing values (how the defaults were chosen).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "animface_project.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "plot_png.h"
#include "suggested_masks_project.h"

namespace {

namespace fs = std::filesystem;

struct Variant {
  std::string name;
  engine::RetargetOverrides overrides;
};

struct Metrics {
  double fit_mm = 0.0;            // mean weighted marker residual over region-frames that weight a marker
  double below_share_mean = 0.0;  // weight on shapes below the influence threshold / all weight, mean region-frame
  double below_share_max = 0.0;   //   and the largest
  double jitter = 0.0;            // median over frames of the largest frame-to-frame change of any curve
  std::vector<double> held_peaks; // per curve: the largest 0.25 s moving average (a held pose's level)
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Metrics measure(const engine::TakeWeights& w, const solver::ShapeMask& influential) {
  Metrics m;
  m.fit_mm = w.summary.mean_fit_rms;
  const int frames = w.frameCount(), shapes = w.shapeCount(), regions = w.regionCount();
  double share_sum = 0.0;
  long share_count = 0;
  for (int f = 0; f < frames; ++f)
    for (int k = 0; k < regions; ++k) {
      double total = 0.0, below = 0.0;
      for (int i = 0; i < shapes; ++i) {
        const double x = w.weight(k, i, f);
        total += x;
        if (influential.size() && !influential(i, k)) below += x;
      }
      const double share = total > 1e-9 ? below / total : 0.0;
      share_sum += share;
      ++share_count;
      m.below_share_max = std::max(m.below_share_max, share);
    }
  m.below_share_mean = share_count ? share_sum / static_cast<double>(share_count) : 0.0;
  std::vector<double> change;
  for (int f = 1; f < frames; ++f)
    change.push_back((w.W.col(f) - w.W.col(f - 1)).cwiseAbs().maxCoeff());
  m.jitter = median(change);
  const int window = std::max(1, static_cast<int>(std::lround(0.25 * w.rate)));
  for (Eigen::Index r = 0; r < w.W.rows(); ++r) {
    double best = 0.0, sum = 0.0;
    for (int f = 0; f < frames; ++f) {
      sum += w.W(r, f);
      if (f >= window) sum -= w.W(r, f - window);
      if (f >= window - 1) best = std::max(best, sum / window);
    }
    m.held_peaks.push_back(best);
  }
  return m;
}

// The worst loss of a held peak, in percent, over each region's leading curve (the one that holds the highest level
// without regularization, if at least 0.3): the expressions the take performs. (Curves that only reach such levels
// in the unregularized solve are mostly the weakly determined shapes whose jitter regularization is for.) `curve`
// receives the row.
double worstPeakLoss(const Metrics& reference, const Metrics& regularized, int shapes, int* curve = nullptr) {
  double worst = 0.0;
  const size_t rows = reference.held_peaks.size();
  for (size_t r = 0; r < rows; ++r) {
    const size_t first = r / static_cast<size_t>(shapes) * static_cast<size_t>(shapes);
    bool leading = true;
    for (size_t o = first; o < first + static_cast<size_t>(shapes) && o < rows; ++o)
      leading = leading && (o == r || reference.held_peaks[o] < reference.held_peaks[r]);
    if (leading && reference.held_peaks[r] >= 0.3) {
      const double loss = 100.0 * (reference.held_peaks[r] - regularized.held_peaks[r]) / reference.held_peaks[r];
      if (loss > worst && curve) *curve = static_cast<int>(r);
      worst = std::max(worst, loss);
    }
  }
  return worst;
}

struct Solved {
  engine::TakeWeights weights;
  engine::RetargetSetup setup;
};

bool solve(const engine::Project& project, const Variant& variant, const fs::path& take_file, Solved& out) {
  engine::TakeCache cache;
  if (auto s = engine::prepareRetarget(project, variant.overrides, cache, out.setup); !s) {
    std::fprintf(stderr, "%s\n", s.text().c_str());
    return false;
  }
  engine::Status status;
  const engine::Take* take = cache.get(take_file, status);
  if (!take) {
    std::fprintf(stderr, "%s\n", status.text().c_str());
    return false;
  }
  if (auto s = engine::solveTakeWeights(out.setup, project, *take, take_file.string(), out.weights); !s) {
    std::fprintf(stderr, "%s\n", s.text().c_str());
    return false;
  }
  return true;
}

void plotCurves(const fs::path& file, const std::string& title, const Solved& before, const Solved& after,
                const std::vector<std::pair<int, int>>& curves) {
  plot::Canvas canvas(1000, 620);
  for (int panel = 0; panel < 2; ++panel) {
    const Solved& s = panel == 0 ? before : after;
    plot::Chart chart;
    chart.title = title + (panel == 0 ? ": before (every shape, no regularization)" : ": after (defaults)");
    chart.x_label = "time (s)";
    chart.y_label = "weight";
    chart.dx = 1.0 / s.weights.rate;
    chart.y_max = 1.0;
    for (size_t c = 0; c < curves.size(); ++c) {
      const auto [k, i] = curves[c];
      plot::Series series{s.weights.region_names[static_cast<size_t>(k)] + "/" +
                              s.weights.shape_names[static_cast<size_t>(i)],
                          {},
                          plot::kPalette[c % 8]};
      for (int f = 0; f < s.weights.frameCount(); ++f)
        series.y.push_back(s.weights.weight(k, i, f));
      chart.series.push_back(std::move(series));
    }
    chart.draw(canvas, 0, panel * 310, 1000, 310);
  }
  canvas.writePng(file.string());
}

// The largest weight a mouth or jaw shape reaches in a region of the upper face (a quadrant "*_upper", a suggested
// "brow_*" or "eye_*"): curves that move nothing there, the spurious weight a mask set should avoid.
double upperFaceMouthPeak(const engine::TakeWeights& w) {
  double peak = 0.0;
  for (int k = 0; k < w.regionCount(); ++k) {
    const std::string& region = w.region_names[static_cast<size_t>(k)];
    if (region.find("upper") == std::string::npos && region.rfind("brow", 0) != 0 && region.rfind("eye", 0) != 0)
      continue;
    for (int i = 0; i < w.shapeCount(); ++i) {
      const std::string& shape = w.shape_names[static_cast<size_t>(i)];
      if (shape.rfind("mouth", 0) != 0 && shape.rfind("jaw", 0) != 0) continue;
      for (int f = 0; f < w.frameCount(); ++f)
        peak = std::max(peak, w.weight(k, i, f));
    }
  }
  return peak;
}

// The takes solved with the defaults under the quadrant masks and under suggested masks (K = 4, 6).
bool compareMaskSets(const engine::Project& project, const fs::path& out, const fs::path& data,
                     const engine::RetargetOverrides& defaults) {
  engine::Rig rig;
  if (auto s = engine::loadRig(project.rig, rig); !s) {
    std::fprintf(stderr, "%s\n", s.text().c_str());
    return false;
  }
  std::vector<std::pair<std::string, engine::Project>> sets = {{"quadrants (hand)", project}};
  for (const int K : {4, 6}) {
    engine::Project suggested;
    if (const std::string problem =
            test_support::withSuggestedMasks(project, rig, K, 512, out / ("suggested-" + std::to_string(K)), suggested);
        !problem.empty()) {
      std::fprintf(stderr, "%s\n", problem.c_str());
      return false;
    }
    sets.push_back({"suggested K=" + std::to_string(K), suggested});
  }
  std::printf("\nmask sets, defaults: take, masks, fit (mm), jitter, solved region/shape pairs, largest mouth or jaw "
              "weight in an upper-face region\n");
  for (const auto& take : test_support::animFaceTakes()) {
    const fs::path take_file = data / "animface-facial-mocap/trc" / take;
    for (const auto& [name, p] : sets) {
      Solved s;
      if (!solve(p, {name, defaults}, take_file, s)) return false;
      const Metrics m = measure(s.weights, s.setup.solved);
      std::printf("%-19s %-18s %8.3f  %6.4f  %4d  %5.2f\n", take.c_str(), name.c_str(), m.fit_mm, m.jitter,
                  static_cast<int>(s.setup.solved.cast<int>().sum()), upperFaceMouthPeak(s.weights));
    }
  }
  return true;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: animface_results OUT_DIR [--sweep]\n");
    return 2;
  }
  const fs::path out = fs::absolute(argv[1]);
  const bool sweep = argc > 2 && std::string(argv[2]) == "--sweep";
  const fs::path data = MOCAPBLEND_SHARED_DATA;
  if (!fs::exists(data / "animface-facial-mocap")) {
    std::fprintf(stderr, "animface_results: %s has no animface-facial-mocap\n", data.c_str());
    return 1;
  }
  const fs::path dir = out / "project";
  const std::string problem = test_support::writeAnimFaceProject(dir, data, [&](const std::string& args) {
    const std::string command =
        std::string("'") + MOCAPBLEND_CLI + "' " + args + " > '" + (out / "cli.log").string() + "' 2>&1 </dev/null";
    return std::system(command.c_str());
  });
  if (!problem.empty()) {
    std::fprintf(stderr, "animface_results: %s (see %s)\n", problem.c_str(), (out / "cli.log").c_str());
    return 1;
  }
  engine::Project project;
  if (auto s = engine::readProject(dir / "project.json", project); !s) {
    std::fprintf(stderr, "%s\n", s.text().c_str());
    return 1;
  }

  const auto overrides = [](double min_influence, double damping, double smoothing) {
    engine::RetargetOverrides o;
    o.min_influence = min_influence;
    o.damping = damping;
    o.smoothing = smoothing;
    o.regularization = solver::Regularization::relative;
    return o;
  };
  engine::RetargetOverrides global;
  global.mode = engine::SolveMode::global;
  global.damping = 0.0;
  global.smoothing = 0.0;
  const Variant kGlobal{"global", global};
  const Variant kBefore{"localized, before", overrides(0.0, 0.0, 0.0)};
  const Variant kInfluence{"localized, influence", overrides(project.min_influence, 0.0, 0.0)};
  const Variant kAfter{"localized, defaults", overrides(project.min_influence, engine::defaultSolverSettings().damping,
                                                        engine::defaultSolverSettings().smoothing)};

  std::printf("take                variant                fit (mm)  below-threshold weight (mean/max)  jitter  "
              "held-peak loss\n");
  for (const auto& take : test_support::animFaceTakes()) {
    const fs::path take_file = data / "animface-facial-mocap/trc" / take;
    Solved g, before, influence, after;
    if (!solve(project, kGlobal, take_file, g) || !solve(project, kBefore, take_file, before) ||
        !solve(project, kInfluence, take_file, influence) || !solve(project, kAfter, take_file, after))
      return 1;
    const solver::ShapeMask& influential = influence.setup.solved;
    const Metrics mg = measure(g.weights, {}), mb = measure(before.weights, influential),
                  mi = measure(influence.weights, influential), ma = measure(after.weights, influential);
    for (const auto& [name, m] : std::vector<std::pair<std::string, const Metrics*>>{
             {kGlobal.name, &mg}, {kBefore.name, &mb}, {kInfluence.name, &mi}, {kAfter.name, &ma}})
      std::printf("%-19s %-22s %8.3f  %14.1f%% / %5.1f%%            %6.4f  %s\n", take.c_str(), name.c_str(), m->fit_mm,
                  100.0 * m->below_share_mean, 100.0 * m->below_share_max, m->jitter,
                  m == &ma
                      ? (std::to_string(worstPeakLoss(mi, ma, after.weights.shapeCount())).substr(0, 4) + "%").c_str()
                      : "");
    if (sweep) {
      for (double damping : {0.0, 0.01, 0.03})
        for (double smoothing : {0.0, 0.3, 0.5, 1.0, 2.0}) {
          Solved s;
          if (!solve(project, {"sweep", overrides(project.min_influence, damping, smoothing)}, take_file, s)) return 1;
          const Metrics m = measure(s.weights, influential);
          int row = 0;
          const double loss = worstPeakLoss(mi, m, s.weights.shapeCount(), &row);
          const int shapes = s.weights.shapeCount();
          std::printf(
              "  sweep damping %-6g smoothing %-5g  fit %.3f mm  jitter %.4f  held-peak loss %.1f%% (%s/%s %.2f "
              "-> %.2f)\n",
              damping, smoothing, m.fit_mm, m.jitter, loss,
              s.weights.region_names[static_cast<size_t>(row / shapes)].c_str(),
              s.weights.shape_names[static_cast<size_t>(row % shapes)].c_str(), mi.held_peaks[row], m.held_peaks[row]);
        }
    }
    // the curves of the take's leading shapes, in the left upper (brows) or left lower (mouth) region
    const std::string stem = fs::path(take).stem().string();
    std::vector<std::pair<int, int>> curves;
    const int k = stem == "EyebrowsMoCap" ? 0 : 2;
    std::vector<std::pair<double, int>> ranked;
    for (int i = 0; i < before.weights.shapeCount(); ++i) {
      double peak = 0.0;
      for (int f = 0; f < before.weights.frameCount(); ++f)
        peak = std::max(peak, before.weights.weight(k, i, f));
      ranked.push_back({-peak, i});
    }
    std::sort(ranked.begin(), ranked.end());
    for (size_t r = 0; r < 4 && r < ranked.size(); ++r)
      curves.push_back({k, ranked[r].second});
    plotCurves(out / ("curves_" + stem + ".png"), stem, before, after, curves);
  }
  if (!compareMaskSets(project, out, data, kAfter.overrides)) return 1;
  std::printf("(fit: weighted marker residual, mean over region-frames whose region weights a marker; below-threshold "
              "weight: share of a region-frame's weight on shapes whose region influence is under %g; jitter: median "
              "over frames of the largest frame-to-frame change of any curve; held-peak loss: the worst drop of a "
              "0.25 s held level >= 0.3 against the unregularized solve)\n",
              project.min_influence);
  return 0;
}
