#include "engine/suggest/basis_suggestion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace engine {
namespace {

constexpr int kCandidates = 8; // local maxima examined per shape

int framesFor(double seconds, double rate, int at_least) {
  return std::max(at_least, static_cast<int>(std::lround(seconds * rate)));
}

constexpr double kDirectionSlack = 0.1;     // a hold's frames keep the peak's cosine to within this (or 3 sigma)
constexpr double kBetterShapeMargin = 0.05; // a frame another shape explains this much better is that shape's

// The lower quartile of `values` (reordered), or 0 when empty. Noise is estimated from the quieter frame-to-frame
// changes: the ramps and the jumps between poses are louder, and may be most of a take's changes.
double lowerQuartile(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::ptrdiff_t>(values.size() / 4);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[static_cast<size_t>(k)];
}

// The noise level of a per-frame series from its frame-to-frame changes: for Gaussian noise of deviation s,
// |x_{f+1} - x_f| is half-normal with deviation s sqrt 2, whose lower quartile is 0.3186 s sqrt 2.
template <typename Series>
double frameNoise(int frames, const std::vector<char>& usable, const Series& x) {
  std::vector<double> steps;
  for (int f = 0; f + 1 < frames; ++f)
    if (usable[f] && usable[f + 1]) steps.push_back(std::abs(x(f + 1) - x(f)));
  return lowerQuartile(steps) / (0.3186 * std::sqrt(2.0));
}

// The plateau around `peak`: the frames whose amplitude along the shape stays within `amplitude_reach` of the level
// `a` around the peak and whose direction stays close to the peak's, cut to max_frames centred on the peak. The
// amplitude is the frame's projection on the shape, so marker noise averages out over all markers.
template <typename Amplitude, typename Cosine>
void holdAround(int frames, const std::vector<char>& usable, int peak, double a, double amplitude_reach,
                double cosine_reach, int max_frames, const Amplitude& amplitude, const Cosine& cosine, int& first,
                int& last) {
  const double c = cosine(peak);
  auto held = [&](int f) {
    return usable[f] && std::abs(amplitude(f) - a) <= amplitude_reach && cosine(f) >= c - cosine_reach;
  };
  const int half = max_frames / 2;
  first = last = peak;
  while (first > 0 && peak - (first - 1) <= half && held(first - 1))
    --first;
  while (last + 1 < frames && (last + 1) - peak <= half && held(last + 1))
    ++last;
}

} // namespace

std::vector<ShapeSuggestion> suggestBasis(const Eigen::MatrixXd& displacement, const Eigen::MatrixXd& predicted,
                                          const std::vector<int>& shapes, const BasisSuggestionOptions& options,
                                          int take) {
  assert(displacement.rows() == predicted.rows() && "displacement and prediction cover the same markers");
  assert(displacement.rows() % 3 == 0 && "three coordinates per marker");
  assert(options.rate > 0.0 && "a positive frame rate");
  const int frames = static_cast<int>(displacement.cols());
  const Eigen::Index markers = displacement.rows() / 3;
  const int min_hold = framesFor(options.min_hold_s, options.rate, 2);
  const int max_hold = framesFor(options.max_hold_s, options.rate, 1);
  const int separation = framesFor(options.min_separation_s, options.rate, 1);

  // frames that can be chosen: every marker present, and moved beyond the noise (rest frames match nothing)
  std::vector<char> usable(frames, 0), moving(frames, 0);
  Eigen::VectorXd norm(frames);
  for (int f = 0; f < frames; ++f) {
    const auto d = displacement.col(f);
    usable[f] = d.allFinite();
    if (!usable[f]) continue;
    norm[f] = d.norm();
    double largest = 0.0;
    for (Eigen::Index q = 0; q < markers; ++q)
      largest = std::max(largest, d.segment<3>(3 * q).squaredNorm());
    moving[f] = std::sqrt(largest) > options.noise_mm;
  }
  // the marker noise: per-coordinate variance from consecutive frames (the median ignores the ramps). It inflates
  // |d_f|, so a small shape's cosine is computed against the frame's motion with the noise taken out.
  // |d_{f+1} - d_f|^2 / (2 s^2) is chi-square with k = 3 #markers degrees of freedom, whose lower quartile is about
  // k - 0.674 sqrt(2k). The correction takes at most 30% off |d_f|^2, so an overestimate cannot inflate a cosine much.
  std::vector<double> steps;
  for (int f = 0; f + 1 < frames; ++f)
    if (usable[f] && usable[f + 1]) steps.push_back((displacement.col(f + 1) - displacement.col(f)).squaredNorm());
  const double k = static_cast<double>(displacement.rows());
  const double noise_variance = lowerQuartile(steps) / (2.0 * std::max(1.0, k - 0.674 * std::sqrt(2.0 * k)));
  for (int f = 0; f < frames; ++f)
    if (usable[f]) norm[f] = std::sqrt(std::max(norm[f] * norm[f] - k * noise_variance, 0.7 * norm[f] * norm[f]));
  // non-finite columns zeroed: they are never read, but must not poison the product below
  Eigen::MatrixXd clean = displacement;
  for (int f = 0; f < frames; ++f)
    if (!usable[f]) clean.col(f).setZero();
  // every shape's dot products with every frame, at once: #shapes by #frames (the best cosine below needs all of
  // them, not only the ones asked for)
  const Eigen::VectorXd all_norms = predicted.colwise().norm().transpose();
  const Eigen::MatrixXd all_dots = predicted.transpose() * clean;
  Eigen::VectorXd best_cosine = Eigen::VectorXd::Zero(frames);
  for (int f = 0; f < frames; ++f)
    if (usable[f] && moving[f])
      for (Eigen::Index i = 0; i < predicted.cols(); ++i)
        if (all_norms[i] > 0.0)
          best_cosine[f] = std::max(best_cosine[f], std::min(1.0, all_dots(i, f) / (all_norms[i] * norm[f])));

  std::vector<ShapeSuggestion> out(shapes.size());
  std::vector<double> value(frames), raw(frames);
  for (size_t s = 0; s < shapes.size(); ++s) {
    ShapeSuggestion& suggestion = out[s];
    suggestion.shape = shapes[s];
    const Eigen::Index row = shapes[s];
    const double p2 = all_norms[row] * all_norms[row];
    if (!(p2 > 0.0)) continue; // the shape does not move any marker: nothing to match
    const double p = std::sqrt(p2);
    auto cosine = [&](int f) { return moving[f] ? std::clamp(all_dots(row, f) / (norm[f] * p), 0.0, 1.0) : 0.0; };
    auto amplitude = [&](int f) { return all_dots(row, f) / p2; };
    // a frame counts for this shape when its motion points along it and no other shape explains it clearly better;
    // the value is averaged over a hold's minimum length, so a plateau beats a noise spike
    for (int f = 0; f < frames; ++f)
      raw[f] = (usable[f] && moving[f] && all_dots(row, f) > 0.0 && cosine(f) >= best_cosine[f] - kBetterShapeMargin)
                   ? std::pow(cosine(f), 4) * amplitude(f)
                   : 0.0;
    const int half_window = min_hold / 2;
    for (int f = 0; f < frames; ++f) {
      double sum = 0.0;
      int count = 0;
      for (int g = std::max(0, f - half_window); g <= std::min(frames - 1, f + half_window); ++g, ++count)
        sum += raw[g];
      value[f] = raw[f] > 0.0 ? sum / count : 0.0;
    }
    // the amplitude around a frame, averaged the same way: the level a hold is measured against
    auto level = [&](int f) {
      double sum = 0.0;
      int count = 0;
      for (int g = std::max(0, f - half_window); g <= std::min(frames - 1, f + half_window); ++g)
        if (usable[g]) sum += amplitude(g), ++count;
      return count ? sum / count : amplitude(f);
    };

    // holds are judged on the averaged amplitude, whose noise is the frames' noise over the square root of the window
    const double level_noise = frameNoise(frames, usable, amplitude) / std::sqrt(2.0 * half_window + 1.0);
    const double cosine_reach = std::max(kDirectionSlack, 3.0 * frameNoise(frames, moving, cosine));
    // candidates: the best frames at least `separation` apart, each judged by the hold around it
    std::vector<int> order;
    for (int f = 0; f < frames; ++f)
      if (value[f] > 0.0) order.push_back(f);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return value[a] > value[b] || (value[a] == value[b] && a < b); });
    struct Candidate {
      BasisHold hold;
      double rank = 0.0;
    };
    std::vector<Candidate> candidates;
    for (int f : order) {
      if (static_cast<int>(candidates.size()) == kCandidates) break;
      bool near = false;
      for (const auto& c : candidates)
        near = near || (f >= c.hold.first - separation && f <= c.hold.last + separation);
      if (near) continue;
      Candidate c;
      c.hold.take = take;
      const double reference = level(f);
      // within the tolerance, or within the noise, but never a quarter of the amplitude away
      const double amplitude_reach =
          std::min(std::max(options.hold_tolerance * reference, 2.0 * level_noise), 0.25 * reference);
      holdAround(frames, usable, f, reference, amplitude_reach, cosine_reach, max_hold, level, cosine, c.hold.first,
                 c.hold.last);
      double score = 0.0, amp = 0.0, rank = 0.0;
      for (int g = c.hold.first; g <= c.hold.last; ++g) {
        score += cosine(g);
        amp += amplitude(g);
        rank += value[g];
      }
      const int length = c.hold.last - c.hold.first + 1;
      c.hold.score = score / length;
      c.hold.amplitude = amp / length;
      c.rank = rank / length * (length >= min_hold ? 1.0 : 0.5);
      candidates.push_back(c);
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.rank > b.rank; });
    for (size_t c = 0; c < candidates.size(); ++c) {
      if (c == 0)
        suggestion.best = candidates[c].hold;
      else if (suggestion.runner_ups.size() < 2)
        suggestion.runner_ups.push_back(candidates[c].hold);
    }
    suggestion.confident = suggestion.best.valid() && suggestion.best.score >= options.min_score;
  }

  markOverlaps(out);
  return out;
}

void markOverlaps(std::vector<ShapeSuggestion>& suggestions) {
  // two shapes that land on overlapping frames: the take cannot tell them apart there
  for (auto& s : suggestions)
    s.overlaps.clear();
  for (size_t a = 0; a < suggestions.size(); ++a)
    for (size_t b = a + 1; b < suggestions.size(); ++b) {
      const BasisHold &x = suggestions[a].best, &y = suggestions[b].best;
      if (x.valid() && y.valid() && x.take == y.take && x.first <= y.last && y.first <= x.last) {
        suggestions[a].overlaps.push_back(static_cast<int>(b));
        suggestions[b].overlaps.push_back(static_cast<int>(a));
      }
    }
}

} // namespace engine
