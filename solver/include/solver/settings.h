#pragma once
// Settings of the blendshape-weight solve, with documented defaults and a validator (one message per field).
#include <string>
#include <vector>

namespace solver {

// Which feasible set the non-neutral weights x = (w_1..w_nb) live in.
enum class Constraint {
  // The paper's Eq. 1 and 2: w >= 0 and sum_{i>=0} w_i = 1 with the neutral weight w_0 = 1 - sum x.
  // In delta form: x >= 0 and sum x <= 1 (so each x_i <= 1).
  simplex,
  // Delta blendshapes (Maya, ARKit): the neutral weight is fixed at 1 and 0 <= x_i <= 1 on the deltas S_i - S_0.
  box,
};

// What scale damping and smoothing are given in.
enum class Regularization {
  // In the squared units of the targets, summed over the region's weighted markers (mm^2 for takes in mm): the
  // same value weighs more on a region with few markers, or on a take in cm, than on a large region or a take in mm.
  absolute,
  // Relative to each region's data term, shape by shape: shape i's penalty is the value times G_ii, the diagonal of
  // D^T A_k^2 D (the weighted squared marker motion of the shape at full weight). For a shape that alone explains
  // the motion, damping d gives the weight 1/(1 + d) of its unpenalized value, and smoothing s moves the weight
  // 1/(1 + s) of the way from the previous frame's to the data's answer each frame: a value of 1 halves. The same
  // value means the same on a 6- and a 40-marker region, on a shape that moves many markers or few (an eyelid, a
  // brow), and on takes in mm or cm.
  relative,
};

const char* constraintName(Constraint c);
// Parses "simplex" or "box"; returns false for anything else.
bool parseConstraint(const std::string& text, Constraint& out);
const char* regularizationName(Regularization r);
// Parses "absolute" or "relative"; returns false for anything else.
bool parseRegularization(const std::string& text, Regularization& out);

struct Settings {
  Constraint constraint = Constraint::simplex;
  double damping = 0.0;   // lambda_d >= 0: penalises sum_{i>=1} w_i^2. 0 is the pure paper.
  double smoothing = 0.0; // lambda_s >= 0: penalises sum_{i>=1} (w_i - w_prev,i)^2 against the previous frame.
  Regularization regularization = Regularization::absolute; // the scale of damping and smoothing
  int max_iterations = 0; // active-set iterations per solve; 0 = automatic, 10 * (#shapes + 1) + 100
};

// One message per invalid field ("damping must be finite and >= 0, got -1"); empty when the settings are valid.
std::vector<std::string> validateSettings(const Settings& settings);

} // namespace solver
