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

const char* constraintName(Constraint c);
// Parses "simplex" or "box"; returns false for anything else.
bool parseConstraint(const std::string& text, Constraint& out);

struct Settings {
  Constraint constraint = Constraint::simplex;
  double damping = 0.0;   // lambda_d >= 0: penalises sum_{i>=1} w_i^2. 0 is the pure paper.
  double smoothing = 0.0; // lambda_s >= 0: penalises sum_{i>=1} (w_i - w_prev,i)^2 against the previous frame.
  int max_iterations = 0; // active-set iterations per solve; 0 = automatic, 10 * (#shapes + 1) + 100
};

// One message per invalid field ("damping must be finite and >= 0, got -1"); empty when the settings are valid.
std::vector<std::string> validateSettings(const Settings& settings);

} // namespace solver
