#include "engine/basis_suggestion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace engine {
namespace {

constexpr int kCandidates = 8;  // local maxima examined per shape

int framesFor(double seconds, double rate, int at_least) {
  return std::max(at_least, static_cast<int>(std::lround(seconds * rate)));
}

// The plateau around `peak`: frames whose displacement stays within tolerance * |d_peak| of d_peak, cut to
// max_frames centred on the peak.
void holdAround(const Eigen::MatrixXd& displacement, const std::vector<char>& usable, int peak, double tolerance,
                int max_frames, int& first, int& last) {
  const auto column = displacement.col(peak);
  const double reach2 = std::pow(tolerance * column.norm(), 2);
  const int frames = static_cast<int>(displacement.cols());
  const int half = max_frames / 2;
  first = last = peak;
  while (first > 0 && peak - (first - 1) <= half && usable[first - 1] &&
         (displacement.col(first - 1) - column).squaredNorm() <= reach2)
    --first;
  while (last + 1 < frames && (last + 1) - peak <= half && usable[last + 1] &&
         (displacement.col(last + 1) - column).squaredNorm() <= reach2)
    ++last;
}

}  // namespace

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
    for (Eigen::Index q = 0; q < markers; ++q) largest = std::max(largest, d.segment<3>(3 * q).squaredNorm());
    moving[f] = std::sqrt(largest) > options.noise_mm;
  }
  // all dot products at once: #shapes by #frames (non-finite columns are never read)
  Eigen::MatrixXd clean = displacement;
  for (int f = 0; f < frames; ++f)
    if (!usable[f]) clean.col(f).setZero();
  Eigen::MatrixXd P(predicted.rows(), static_cast<Eigen::Index>(shapes.size()));
  for (size_t s = 0; s < shapes.size(); ++s) P.col(static_cast<Eigen::Index>(s)) = predicted.col(shapes[s]);
  const Eigen::MatrixXd dots = P.transpose() * clean;

  std::vector<ShapeSuggestion> out(shapes.size());
  std::vector<double> value(frames);
  for (size_t s = 0; s < shapes.size(); ++s) {
    ShapeSuggestion& suggestion = out[s];
    suggestion.shape = shapes[s];
    const double p2 = P.col(static_cast<Eigen::Index>(s)).squaredNorm();
    if (!(p2 > 0.0)) continue;  // the shape does not move any marker: nothing to match
    const double p = std::sqrt(p2);
    auto cosine = [&](int f) { return moving[f] ? std::max(0.0, dots(s, f) / (norm[f] * p)) : 0.0; };
    auto amplitude = [&](int f) { return dots(s, f) / p2; };
    for (int f = 0; f < frames; ++f)
      value[f] = (usable[f] && moving[f] && dots(s, f) > 0.0) ? std::pow(cosine(f), 4) * amplitude(f) : 0.0;

    // candidates: the best frames at least `separation` apart, each judged by the hold around it
    std::vector<int> order;
    for (int f = 0; f < frames; ++f)
      if (value[f] > 0.0) order.push_back(f);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return value[a] > value[b] || (value[a] == value[b] && a < b); });
    struct Candidate {
      BasisHold hold;
      double rank = 0.0;
    };
    std::vector<Candidate> candidates;
    for (int f : order) {
      if (static_cast<int>(candidates.size()) == kCandidates) break;
      bool near = false;
      for (const auto& c : candidates) near = near || (f >= c.hold.first - separation && f <= c.hold.last + separation);
      if (near) continue;
      Candidate c;
      c.hold.take = take;
      holdAround(displacement, usable, f, options.hold_tolerance, max_hold, c.hold.first, c.hold.last);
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
  for (auto& s : suggestions) s.overlaps.clear();
  for (size_t a = 0; a < suggestions.size(); ++a)
    for (size_t b = a + 1; b < suggestions.size(); ++b) {
      const BasisHold &x = suggestions[a].best, &y = suggestions[b].best;
      if (x.valid() && y.valid() && x.take == y.take && x.first <= y.last && y.first <= x.last) {
        suggestions[a].overlaps.push_back(static_cast<int>(b));
        suggestions[b].overlaps.push_back(static_cast<int>(a));
      }
    }
}

}  // namespace engine
