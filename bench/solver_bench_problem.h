#pragma once
// The synthetic face take that every figure of solver_bench is measured on: a rig, its region masks and one minute
// of smoothly varying, noisy, occasionally occluded marker targets.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace bench {

// Sizes and randomness of the synthetic take. The defaults are the benchmark's problem.
struct SolverBenchProblemOptions {
  int shapes = 53;           // #shapes, the non-neutral poses (the ICT face rig has 53)
  int markers = 85;          // #markers (the paper's marker count); >= 7
  int frames = 7200;         // #frames: one minute at 120 fps
  double noise_mm = 0.2;     // standard deviation of the i.i.d. Gaussian noise on every target coordinate
  int occlusion_events = 40; // how many times a marker drops out (for 5 to 60 frames each)
  std::uint64_t seed = 20240611;
};

// A rig, 8 soft region masks and a take. Units are millimetres; frame f is at time f / 120 s.
struct SolverBenchProblem {
  // 3*#markers by (#shapes+1): column 0 is the neutral marker layout (x0,y0,z0,x1,..) on a face-like surface about
  // 150 mm wide and 180 mm tall (x right, y up, z out of the face); column i is pose i.
  Eigen::MatrixXd S;
  // #markers by 8: soft region masks a_kq in [0, 1], each row sums to 1. Column k = 2 * band + side with bands
  // brow, eye, cheek, mouth (top to bottom) and sides left (0), right (1).
  Eigen::MatrixXd A;
  std::vector<std::string> region_names; // 8 names, e.g. "brow_left"
  // #shapes by #frames: the ground-truth weights, smooth in time, sparse, x >= 0 and sum(x) <= 0.95.
  Eigen::MatrixXd truth;
  // 3*#markers by #frames targets: S_0 + D truth + noise, NaN for missing markers.
  Eigen::MatrixXd T;
  // #markers by #frames: 1 = present, 0 = occluded.
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> present;
  std::vector<int> mirror; // #shapes: the left/right partner of each shape, or -1 for the unpaired ones
};

// Builds the synthetic take, deterministically from options.seed.
//
// Neutral: markers on z = 70 sqrt(1 - (x/85)^2 - (y/115)^2) plus a nose bump, placed by dart throwing as left/right
// mirror pairs plus a few on the midline. Each pose moves the markers within a radius of 25-55 mm of its centre by a
// smooth bump (1 - (d/rho)^2)^2 times a displacement of 1.5-6 mm (with a little radial stretch), so poses are spatially
// localized like real blendshapes; 20 of them form left/right mirror pairs. Weights are sums of smooth raised-cosine
// pulses (symmetric pairs often fire together), scaled down wherever their sum would pass 0.95.
// @param[in] options  sizes and seed; shapes >= 1, markers >= 7, frames >= 1
// @return the problem.
SolverBenchProblem solverBenchProblem(const SolverBenchProblemOptions& options = {});

} // namespace bench
