#pragma once
// What one solve did. "Could not run" (SolveError) is kept apart from "how well it ran" (SolveStatus).
namespace solver {

enum class SolveError {
  none,
  non_finite_target, // a present marker has a NaN or Inf coordinate
};

enum class SolveStatus {
  converged,       // the KKT conditions hold
  iteration_limit, // stopped at Settings::max_iterations; the weights are feasible but may not be optimal
  not_run,         // the solve did not run (see SolveError)
};

struct SolveInfo {
  SolveError error = SolveError::none;
  SolveStatus status = SolveStatus::not_run;
  int iterations = 0;         // active-set iterations (0 when the warm start was already optimal... plus the check)
  double objective = 0.0;     // sum_q a_q^2 ||(S w - t)_q||^2 + damping + smoothing terms, at the returned weights
  double fit_rms = 0.0;       // sqrt(sum_q a_q^2 ||(S w - t)_q||^2 / sum_q a_q^2) over present markers (target units);
                              // 0 and meaningless when marker_weight is 0
  double marker_weight = 0.0; // sum_q a_q^2 over the present markers: 0 when the region weights none of them
  double kkt_residual = 0.0;  // max KKT violation relative to the problem's gradient scale
  int present_markers = 0;    // markers that took part in the solve
};

} // namespace solver
