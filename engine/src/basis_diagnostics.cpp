#include "engine/suggest/basis_diagnostics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

namespace engine {
namespace {

std::string quoted(const std::string& name) {
  return "\"" + name + "\"";
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string framesText(const BasisFrames& frames) {
  return frames.take.filename().string() + " " +
         (frames.first == frames.last ? "frame " + std::to_string(frames.first)
                                      : "frames " + std::to_string(frames.first) + "-" + std::to_string(frames.last));
}

// cosine of two vectors; 0 when either is zero
double cosine(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const double n = x.norm() * y.norm();
  return n > 0.0 ? x.dot(y) / n : 0.0;
}

} // namespace

BasisDiagnostics basisDiagnostics(const Eigen::MatrixXd& S, const Eigen::MatrixXd& A,
                                  const std::vector<BasisFrames>& poses, const BasisDiagnosticsOptions& options) {
  assert(S.rows() == 3 * A.rows() && "S and A cover the same markers");
  assert(S.cols() >= 1 && "S holds the neutral");
  const int shapes = static_cast<int>(S.cols()) - 1, markers = static_cast<int>(A.rows());
  const int regions = static_cast<int>(A.cols());
  BasisDiagnostics out;
  out.noise_mm = options.noise_mm;
  out.poses = poses;
  const Eigen::MatrixXd D = S.rightCols(shapes).colwise() - S.col(0);

  // all face markers
  for (int a = 0; a < shapes; ++a)
    for (int b = a + 1; b < shapes; ++b) {
      const double c = cosine(D.col(a), D.col(b));
      if (c >= options.duplicate_cosine) out.near_duplicates.push_back({a, b, -1, c});
    }
  // identical frames (the same take and range): a near-duplicate by construction, named as such
  for (int a = 0; a < shapes && a < static_cast<int>(poses.size()); ++a)
    for (int b = a + 1; b < shapes && b < static_cast<int>(poses.size()); ++b)
      if (!poses[a].from_rig && poses[a] == poses[b]) out.same_frames.emplace_back(a, b);

  // per region: weighted displacements, which markers the region sees, and what it observes
  for (int k = 0; k < regions; ++k) {
    RegionObservation observation;
    observation.region = k;
    Eigen::MatrixXd weighted = D;
    for (int q = 0; q < markers; ++q) {
      weighted.middleRows(3 * q, 3) *= A(q, k);
      observation.weighted_markers += A(q, k) >= 0.5;
    }
    std::vector<char> observed(shapes, 0);
    for (int i = 0; i < shapes; ++i) {
      double largest = 0.0;
      for (int q = 0; q < markers; ++q)
        largest = std::max(largest, weighted.col(i).segment<3>(3 * q).norm());
      observed[i] = largest >= options.noise_mm;
      if (!observed[i]) observation.unobserved.push_back(i);
    }
    out.regions.push_back(observation);
    if (regions == 1) continue; // the global solve: the all-marker pairs above say it
    for (int a = 0; a < shapes; ++a)
      for (int b = a + 1; b < shapes; ++b) {
        if (!observed[a] || !observed[b]) continue;
        const bool everywhere = std::any_of(out.near_duplicates.begin(), out.near_duplicates.end(),
                                            [&](const auto& d) { return d.region < 0 && d.a == a && d.b == b; });
        if (everywhere) continue;
        const double c = cosine(weighted.col(a), weighted.col(b));
        if (c >= options.duplicate_cosine) out.near_duplicates.push_back({a, b, k, c});
      }
  }
  return out;
}

std::vector<std::string> basisWarnings(const BasisDiagnostics& diagnostics, const std::vector<std::string>& shapes,
                                       const std::vector<std::string>& regions) {
  std::vector<std::string> warnings;
  for (const auto& [a, b] : diagnostics.same_frames)
    warnings.push_back("basis: shapes " + quoted(shapes[a]) + " and " + quoted(shapes[b]) + " use the same frames (" +
                       framesText(diagnostics.poses[a]) + "): give each the frames where the actor holds it");
  for (const auto& d : diagnostics.near_duplicates) {
    const std::string pair = quoted(shapes[d.a]) + " and " + quoted(shapes[d.b]);
    if (d.region < 0)
      warnings.push_back("basis: the poses of " + pair + " are near-duplicates (cosine " + fixed(d.cosine, 3) +
                         " over all face markers): the solver cannot tell them apart and will put the weight on one "
                         "of them; capture each on its own (for a split L/R rig, a one-sided pose per side), or give "
                         "them \"rig\"");
    else
      warnings.push_back("basis: in region " + quoted(regions[d.region]) + " the poses of " + pair +
                         " move its markers almost alike (cosine " + fixed(d.cosine, 3) +
                         "): that region cannot tell them apart; check both poses, or add markers there");
  }
  return warnings;
}

std::vector<std::string> observationReport(const BasisDiagnostics& diagnostics, const std::vector<std::string>& shapes,
                                           const std::vector<std::string>& regions) {
  std::vector<std::string> lines;
  for (const auto& r : diagnostics.regions) {
    if (r.unobserved.empty()) continue;
    std::string names;
    for (int i : r.unobserved)
      names += (names.empty() ? "" : ", ") + shapes[i];
    lines.push_back("region " + quoted(regions[r.region]) + " (" + std::to_string(r.weighted_markers) +
                    " weighted markers) barely observes " + std::to_string(r.unobserved.size()) + " of " +
                    std::to_string(shapes.size()) + " shapes (their poses move its markers by less than " +
                    fixed(diagnostics.noise_mm, 1) + " mm): " + names);
  }
  return lines;
}

} // namespace engine
