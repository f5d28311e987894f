#include "engine/solve/head_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace engine {
namespace {

std::string millimetres(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f mm", value);
  return text;
}

// The q-quantile (0..1) of values, by nth_element (values is reordered).
double quantile(std::vector<float>& values, double q) {
  const size_t k = static_cast<size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

} // namespace

HeadFitStats headFitStats(const std::vector<float>& head_rms, double threshold_mm) {
  HeadFitStats stats;
  stats.threshold_mm = threshold_mm;
  std::vector<float> aligned;
  aligned.reserve(head_rms.size());
  int run_start = -1;
  for (size_t f = 0; f < head_rms.size(); ++f) {
    const float rms = head_rms[f];
    const bool over = !std::isnan(rms) && rms > threshold_mm;
    if (!std::isnan(rms)) {
      aligned.push_back(rms);
      if (rms > stats.max_mm) {
        stats.max_mm = rms;
        stats.max_frame = static_cast<int>(f);
      }
    }
    if (over) {
      ++stats.over_frames;
      if (run_start < 0) run_start = static_cast<int>(f);
    } else if (run_start >= 0) {
      stats.over_runs.emplace_back(run_start, static_cast<int>(f) - 1);
      run_start = -1;
    }
  }
  if (run_start >= 0) stats.over_runs.emplace_back(run_start, static_cast<int>(head_rms.size()) - 1);
  stats.aligned_frames = static_cast<int>(aligned.size());
  if (!aligned.empty()) stats.median_mm = quantile(aligned, 0.5);
  return stats;
}

std::vector<double> headMarkerDistanceChange(const Take& take, const TakeBinding& binding) {
  const int heads = static_cast<int>(binding.head.size());
  std::vector<double> change(heads, 0.0);
  if (heads < 2) return change;
  // pairwise change of distance, 99th - 1st percentile (one glitched frame does not make a marker non-rigid)
  Eigen::MatrixXd pair_change = Eigen::MatrixXd::Zero(heads, heads);
  std::vector<float> distance;
  distance.reserve(take.frameCount());
  for (int a = 0; a < heads; ++a)
    for (int b = a + 1; b < heads; ++b) {
      distance.clear();
      for (int f = 0; f < take.frameCount(); ++f)
        if (take.present(f, binding.head[a]) && take.present(f, binding.head[b]))
          distance.push_back((take.position(f, binding.head[a]) - take.position(f, binding.head[b])).norm());
      if (distance.size() < 2) continue;
      const double low = quantile(distance, 0.01), high = quantile(distance, 0.99);
      pair_change(a, b) = pair_change(b, a) = high - low;
    }
  std::vector<float> others;
  for (int a = 0; a < heads; ++a) {
    others.clear();
    for (int b = 0; b < heads; ++b)
      if (b != a) others.push_back(static_cast<float>(pair_change(a, b)));
    // the median over the others, the lower one for an even count (a rigid marker's pair with a sliding one is
    // the outlier, not the rule)
    std::sort(others.begin(), others.end());
    change[a] = others[(others.size() - 1) / 2];
  }
  return change;
}

std::string frameRunsText(const std::vector<std::pair<int, int>>& runs, int limit) {
  std::string text;
  const int count = static_cast<int>(runs.size());
  for (int i = 0; i < count && i < limit; ++i) {
    if (!text.empty()) text += ", ";
    text += std::to_string(runs[i].first);
    if (runs[i].second != runs[i].first) {
      text += '-';
      text += std::to_string(runs[i].second);
    }
  }
  if (count > limit) {
    text += ", ... (";
    text += std::to_string(count - limit);
    text += " more)";
  }
  std::string prefix = count == 1 && runs[0].first == runs[0].second ? "frame " : "frames ";
  prefix += text;
  return prefix;
}

std::string headFitSummary(const HeadFitStats& stats) {
  if (stats.aligned_frames == 0) return "head-marker fit after alignment: no aligned frame";
  return "head-marker fit after alignment: median " + millimetres(stats.median_mm) + ", max " +
         millimetres(stats.max_mm) + " (frame " + std::to_string(stats.max_frame) + ")";
}

std::vector<std::string> headFitWarnings(const HeadFitStats& stats, const std::vector<double>& distance_change,
                                         const std::vector<std::string>& head_markers) {
  std::vector<std::string> warnings;
  if (stats.over_frames > 0)
    warnings.push_back(headFitSummary(stats) + "; " + std::to_string(stats.over_frames) + " frame" +
                       (stats.over_frames == 1 ? "" : "s") + " over " + millimetres(stats.threshold_mm) + " (" +
                       frameRunsText(stats.over_runs) + "): the head markers are not moving rigidly there");
  std::vector<size_t> sliding;
  for (size_t h = 0; h < distance_change.size() && h < head_markers.size(); ++h)
    if (distance_change[h] > kHeadRigidityThresholdMm) sliding.push_back(h);
  if (sliding.size() * 2 > distance_change.size()) {
    // most of them slide: naming each would only say "leave them all out"
    const auto [low, high] = std::minmax_element(distance_change.begin(), distance_change.end());
    warnings.push_back("the head markers are not rigid: their distances to each other change by " + millimetres(*low) +
                       " to " + millimetres(*high) + " over the take (more than " +
                       millimetres(kHeadRigidityThresholdMm) +
                       " for most of them), so every stabilized frame carries that error; put head markers on bone "
                       "(nose bridge, temples) or a head band");
    return warnings;
  }
  for (size_t h : sliding)
    warnings.push_back("head marker \"" + head_markers[h] + "\" is not rigid: its distances to the other head " +
                       "markers change by " + millimetres(distance_change[h]) + " over the take (more than " +
                       millimetres(kHeadRigidityThresholdMm) + "); leave it out of markers.head");
  return warnings;
}

} // namespace engine
