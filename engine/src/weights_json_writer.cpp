#include "engine/export/weights_json_writer.h"

#include "engine/solve/head_fit.h"

#include <cassert>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "engine/export/region_shape_targets.h"
#include "engine/io/atomic_file.h"
#include "engine/solve/head_fit.h"

namespace engine {

Status writeWeightsJson(const std::filesystem::path& path, const TakeWeights& weights, std::optional<double> tolerance,
                        KeyCount* keys) {
  assert(!(tolerance && *tolerance < 0.0) && "tolerance must be >= 0");
  using nlohmann::json;
  const int frames = weights.frameCount();
  const bool global = weights.mode == SolveMode::global;
  json doc;
  doc["format"] = "mocapblend-weights";
  doc["version"] = 1;
  doc["project"] = weights.project_file;
  doc["take"] = weights.take_file;
  doc["rate"] = weights.rate;
  doc["first_frame"] = weights.first_frame;
  doc["frame_count"] = frames;
  doc["mode"] = solveModeName(weights.mode);
  doc["solver"] = {{"constraint", solver::constraintName(weights.settings.constraint)},
                   {"damping", weights.settings.damping},
                   {"smoothing", weights.settings.smoothing},
                   {"regularization", solver::regularizationName(weights.settings.regularization)},
                   {"max_iterations", weights.settings.max_iterations}};
  doc["regions"] = weights.region_names;
  doc["shapes"] = weights.shape_names;
  doc["unsolved_frames"] = weights.summary.unsolved_frame_indices;
  const RetargetSummary& s = weights.summary;
  doc["summary"] = {{"frames", s.frames},
                    {"unsolved_frames", s.unsolved_frames},
                    {"too_few_head_marker_frames", s.too_few_head_frames},
                    {"collinear_head_marker_frames", s.collinear_head_frames},
                    {"iteration_limit_solves", s.iteration_limit_solves},
                    {"mean_fit_rms_mm", s.mean_fit_rms}};
  // per region, over the frames where it weights a present marker; null for a region that never does
  json region_fit = json::object();
  for (size_t k = 0; k < weights.region_names.size(); ++k) {
    const bool known = k < s.region_fit_rms.size() && std::isfinite(s.region_fit_rms[k]);
    region_fit[weights.region_names[k]] = known ? json(s.region_fit_rms[k]) : json(nullptr);
  }
  doc["summary"]["region_fit_rms_mm"] = region_fit;
  doc["key_reduction"] = nullptr;
  // how rigid the head markers were: the head-marker RMS after alignment over the take (null without head markers)
  doc["head_fit"] = nullptr;
  if (!s.head_rms.empty()) {
    const HeadFitStats fit = headFitStats(s.head_rms);
    json over = json::array();
    for (const auto& [first, last] : fit.over_runs)
      over.push_back({first, last});
    doc["head_fit"] = {{"median_mm", fit.median_mm},     {"max_mm", fit.max_mm},
                       {"max_frame", fit.max_frame},     {"threshold_mm", fit.threshold_mm},
                       {"frames_over", fit.over_frames}, {"runs_over", over}};
  }

  // The curves are streamed one at a time instead of built into one document and dumped (which held every value
  // as a json node plus the whole text: 3.6x the CSV path's peak on an hour-long take). The output is the same
  // bytes as doc.dump(): keys in sorted order ("curves" first), compact separators.
  const std::vector<RegionShapeTarget> targets =
      allRegionShapeTargets(weights.region_names, weights.shape_names, global);
  KeyCount count;
  std::vector<double> curve(static_cast<size_t>(frames));
  const auto dump = [](const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); };
  const Status status = writeFileAtomically(path, [&](std::ostream& stream) -> std::string {
    stream << "{\"curves\":[";
    for (size_t index = 0; index < targets.size(); ++index) {
      const RegionShapeTarget& t = targets[index];
      const Eigen::Index row = static_cast<Eigen::Index>(t.region) * weights.shapeCount() + t.shape;
      for (int j = 0; j < frames; ++j) {
        curve[static_cast<size_t>(j)] = weights.W(row, j);
        if (!std::isfinite(curve[static_cast<size_t>(j)]))
          return "curve \"" + t.name + "\" has a non-finite weight at frame " + std::to_string(j);
      }
      json entry = {{"region", weights.region_names[static_cast<size_t>(t.region)]},
                    {"shape", weights.shape_names[static_cast<size_t>(t.shape)]},
                    {"name", t.name}};
      if (!weights.solves(t.region, t.shape)) entry["solved"] = false; // left out by region influence: all zeros
      count.total += frames;
      if (tolerance) {
        const std::vector<int> kept = reduceKeys(curve, *tolerance);
        json values = json::array();
        for (int j : kept)
          values.push_back(curve[static_cast<size_t>(j)]);
        entry["frames"] = kept;
        entry["values"] = std::move(values);
        count.kept += static_cast<long>(kept.size());
      } else {
        entry["values"] = curve;
        count.kept += frames;
      }
      if (index > 0) stream << ',';
      stream << dump(entry);
      if (!stream) return writeFailure();
    }
    stream << ']';
    if (tolerance)
      doc["key_reduction"] = {{"tolerance", *tolerance}, {"kept_keys", count.kept}, {"total_keys", count.total}};
    // the other keys all sort after "curves": the rest of the document without its opening brace
    const std::string rest = dump(doc);
    stream << ',' << std::string_view(rest).substr(1) << '\n';
    return stream ? "" : writeFailure();
  });
  if (!status) return status;
  if (keys) *keys = count;
  return Status::success();
}

} // namespace engine
