#include "solver_bench_problem.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace bench {
namespace {

constexpr int kRegions = 8;
constexpr double kRate = 120.0;        // frames per second
constexpr double kMaxWeightSum = 0.95; // ground truth stays strictly inside the simplex
constexpr double kHalfWidth = 75.0;    // face ellipse in the (x, y) plane, mm
constexpr double kHalfHeight = 90.0;

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

// Depth of the face-like surface at (x, y): an ellipsoidal cap plus a nose.
double faceDepth(double x, double y) {
  const double cap = 1.0 - (x / 85.0) * (x / 85.0) - (y / 115.0) * (y / 115.0);
  const double nose = 18.0 * std::exp(-x * x / (2.0 * 9.0 * 9.0) - (y - 5.0) * (y - 5.0) / (2.0 * 18.0 * 18.0));
  return 70.0 * std::sqrt(std::max(cap, 0.0)) + nose;
}

bool insideFace(double x, double y) {
  return (x / kHalfWidth) * (x / kHalfWidth) + (y / kHalfHeight) * (y / kHalfHeight) <= 1.0;
}

// Marker (x, y) positions: mirror pairs on the right half by dart throwing, then the midline markers.
std::vector<Eigen::Vector2d> markerLayout(int markers, std::mt19937_64& rng) {
  const int midline = markers % 2 == 1 ? 5 : 6;
  const int pairs = (markers - midline) / 2;
  std::uniform_real_distribution<double> ux(8.0, kHalfWidth), uy(-kHalfHeight, kHalfHeight);
  std::vector<Eigen::Vector2d> right;
  // shrink the spacing until the pairs fit (the first radius fits 40 pairs comfortably)
  for (double spacing = 14.0; static_cast<int>(right.size()) < pairs; spacing *= 0.9) {
    right.clear();
    for (int attempt = 0; attempt < 20000 && static_cast<int>(right.size()) < pairs; ++attempt) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      if (!insideFace(p.x(), p.y())) continue;
      bool far = true;
      for (const auto& r : right)
        far = far && (r - p).norm() >= spacing;
      if (far) right.push_back(p);
    }
  }
  std::vector<Eigen::Vector2d> layout;
  for (const auto& p : right) {
    layout.emplace_back(-p.x(), p.y());
    layout.push_back(p);
  }
  // forehead, nose bridge, nose tip, upper lip, chin (and the lower lip for an even count)
  const double midline_y[] = {70.0, 30.0, 0.0, -35.0, -80.0, -55.0};
  for (int i = 0; i < midline; ++i)
    layout.emplace_back(0.0, midline_y[i]);
  return layout;
}

struct Pose {
  Eigen::Vector2d center;
  double radius = 0.0;
  Eigen::Vector3d displacement;
  double stretch = 0.0; // radial expansion (> 0) or contraction (< 0), in units of |displacement| per radius
};

// The pose delta of one marker: a smooth bump of compact support times a displacement with a little radial stretch.
Eigen::Vector3d poseDelta(const Pose& pose, const Eigen::Vector3d& p) {
  const Eigen::Vector2d offset = p.head<2>() - pose.center;
  const double u2 = offset.squaredNorm() / (pose.radius * pose.radius);
  if (u2 >= 1.0) return Eigen::Vector3d::Zero();
  const double bump = (1.0 - u2) * (1.0 - u2);
  Eigen::Vector3d radial(offset.x(), offset.y(), 0.0);
  radial *= pose.stretch * pose.displacement.norm() / pose.radius;
  return bump * (pose.displacement + radial);
}

Pose randomPose(std::mt19937_64& rng, bool midline) {
  std::uniform_real_distribution<double> ux(midline ? 0.0 : 10.0, 60.0), uy(-80.0, 75.0), uniform(0.0, 1.0);
  std::normal_distribution<double> normal;
  Pose pose;
  do {
    pose.center = Eigen::Vector2d(midline ? 0.0 : ux(rng), uy(rng));
  } while (!insideFace(pose.center.x(), pose.center.y()));
  pose.radius = midline ? 35.0 + 25.0 * uniform(rng) : 25.0 + 25.0 * uniform(rng);
  Eigen::Vector3d direction(normal(rng), normal(rng), 0.6 * normal(rng));
  if (midline) direction.x() = 0.0; // symmetric poses (jaw open, pucker) move along the midline plane
  pose.displacement = (1.5 + 4.5 * uniform(rng)) * direction.normalized();
  pose.stretch = 0.6 * (uniform(rng) - 0.5);
  return pose;
}

// A raised-cosine pulse with a smooth plateau: 0 outside [start, start + length], amplitude in the middle.
double pulse(double t, double start, double length, double amplitude) {
  const double u = (t - start) / length;
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double ramp = 0.3; // attack and release take 30% of the pulse each
  double s = 1.0;
  if (u < ramp) s = 0.5 - 0.5 * std::cos(std::numbers::pi * u / ramp);
  if (u > 1.0 - ramp) s = 0.5 - 0.5 * std::cos(std::numbers::pi * (1.0 - u) / ramp);
  return amplitude * s;
}

} // namespace

SolverBenchProblem solverBenchProblem(const SolverBenchProblemOptions& options) {
  assert(options.shapes >= 1 && options.markers >= 7 && options.frames >= 1 && "problem sizes out of range");
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal;
  const int nm = options.markers, nb = options.shapes, frames = options.frames;
  SolverBenchProblem problem;

  // [SECTION] neutral layout on the face-like surface
  const std::vector<Eigen::Vector2d> layout = markerLayout(nm, rng);
  std::vector<Eigen::Vector3d> neutral(nm);
  for (int q = 0; q < nm; ++q)
    neutral[q] = Eigen::Vector3d(layout[q].x(), layout[q].y(), faceDepth(layout[q].x(), layout[q].y()));

  // [SECTION] poses: left/right mirror pairs first, then the unpaired ones on the midline
  const int pairs = std::min(20, nb / 3);
  std::vector<Pose> poses;
  problem.mirror.assign(nb, -1);
  for (int i = 0; i < pairs; ++i) {
    Pose right = randomPose(rng, false);
    Pose left = right;
    left.center.x() = -right.center.x();
    left.displacement.x() = -right.displacement.x();
    problem.mirror[2 * i] = 2 * i + 1;
    problem.mirror[2 * i + 1] = 2 * i;
    poses.push_back(left);
    poses.push_back(right);
  }
  while (static_cast<int>(poses.size()) < nb)
    poses.push_back(randomPose(rng, true));
  problem.S.resize(3 * nm, nb + 1);
  for (int q = 0; q < nm; ++q) {
    problem.S.block<3, 1>(3 * q, 0) = neutral[q];
    for (int i = 0; i < nb; ++i)
      problem.S.block<3, 1>(3 * q, i + 1) = neutral[q] + poseDelta(poses[i], neutral[q]);
  }

  // [SECTION] soft region masks: 4 horizontal bands times 2 sides, smooth transitions, a partition of unity
  const double band_edges[] = {45.0, 10.0, -30.0};   // brow|eye, eye|cheek, cheek|mouth, mm
  const double band_blend = 10.0, side_blend = 12.0; // half-widths of the transitions, mm
  problem.A.resize(nm, kRegions);
  for (int q = 0; q < nm; ++q) {
    const double x = neutral[q].x(), y = neutral[q].y();
    double above[3]; // smooth indicator of "above edge e"
    for (int e = 0; e < 3; ++e)
      above[e] = smoothstep((y - band_edges[e] + band_blend) / (2.0 * band_blend));
    const double band[4] = {above[0], above[1] - above[0], above[2] - above[1], 1.0 - above[2]};
    const double right = smoothstep((x + side_blend) / (2.0 * side_blend));
    for (int b = 0; b < 4; ++b) {
      problem.A(q, 2 * b) = band[b] * (1.0 - right);
      problem.A(q, 2 * b + 1) = band[b] * right;
    }
  }
  for (const char* band : {"brow", "eye", "cheek", "mouth"})
    for (const char* side : {"left", "right"})
      problem.region_names.push_back(std::string(band) + "_" + side);

  // [SECTION] ground-truth weights: a few smooth pulses per shape; mirror pairs often fire together
  problem.truth = Eigen::MatrixXd::Zero(nb, frames);
  const double duration = frames / kRate;
  std::poisson_distribution<int> pulse_count(3.0 * duration / 60.0);
  for (int i = 0; i < nb; ++i) {
    const int count = pulse_count(rng);
    for (int p = 0; p < count; ++p) {
      const double start = (duration + 1.0) * uniform(rng) - 1.0, length = 0.4 + 2.1 * uniform(rng);
      const double amplitude = 0.15 + 0.65 * uniform(rng);
      const bool symmetric = problem.mirror[i] >= 0 && uniform(rng) < 0.6;
      const double partner_amplitude = amplitude * (0.8 + 0.4 * uniform(rng));
      const double partner_start = start + 0.1 * (uniform(rng) - 0.5);
      for (int f = 0; f < frames; ++f) {
        const double t = f / kRate;
        problem.truth(i, f) += pulse(t, start, length, amplitude);
        if (symmetric) problem.truth(problem.mirror[i], f) += pulse(t, partner_start, length, partner_amplitude);
      }
    }
  }
  for (int f = 0; f < frames; ++f) {
    const double sum = problem.truth.col(f).sum();
    if (sum > kMaxWeightSum) problem.truth.col(f) *= kMaxWeightSum / sum;
  }

  // [SECTION] targets: the blend plus noise, then the occlusions
  const Eigen::MatrixXd D = problem.S.rightCols(nb).colwise() - problem.S.col(0);
  problem.T = (D * problem.truth).colwise() + problem.S.col(0);
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < 3 * nm; ++i)
      problem.T(i, f) += options.noise_mm * normal(rng);
  problem.present.setOnes(nm, frames);
  std::uniform_int_distribution<int> any_marker(0, nm - 1), any_frame(0, frames - 1), length(5, 60);
  for (int e = 0; e < options.occlusion_events; ++e) {
    const int q = any_marker(rng), begin = any_frame(rng), end = std::min(frames, begin + length(rng));
    for (int f = begin; f < end; ++f) {
      problem.present(q, f) = 0;
      problem.T.block<3, 1>(3 * q, f).setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
  return problem;
}

} // namespace bench
