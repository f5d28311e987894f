#include "solver_options.h"

namespace cli {

std::set<std::string> withSolverOptions(std::set<std::string> names) {
  names.insert({"--mode", "--constraint", "--damping", "--smoothing", "--regularization", "--min-influence"});
  return names;
}

const char* const kSolverOptionsHelp =
    "  --mode M            localized (one solve per painted region) or global (one solve)\n"
    "  --constraint C      simplex (w >= 0, sum w = 1, the paper) or box (0 <= w <= 1 on deltas)\n"
    "  --damping X         penalty on the weights' size (>= 0)\n"
    "  --smoothing X       penalty on the change from the previous frame (>= 0)\n"
    "  --regularization R  the scale of --damping and --smoothing (default: the project's solver.regularization):\n"
    "                      relative: per shape, relative to its own marker motion in the region: damping 1 halves\n"
    "                        a weight, smoothing 1 moves each frame's weights halfway from the previous frame's to\n"
    "                        the data's; the same value works on small and large regions, on shapes that move few\n"
    "                        markers or many, and on takes in mm or cm (new projects: damping 0, smoothing 1);\n"
    "                      absolute: in mm^2 summed over the region's weighted markers (projects without the key)\n"
    "  --min-influence X   a region solves only the shapes whose deformation its mask covers at least this share\n"
    "                      of (0 to 1, default the project's solver.min_influence, 0.05); 0 solves every shape\n";

std::string withSolverOptionsHelp(const std::string& before, const std::string& after) {
  return before + kSolverOptionsHelp + after;
}

bool parseSolverOptions(const Arguments& args, engine::RetargetOverrides& overrides, std::string& problem) {
  if (!args.number("--damping", overrides.damping, problem) ||
      !args.number("--smoothing", overrides.smoothing, problem) ||
      !args.number("--min-influence", overrides.min_influence, problem))
    return false;
  if (overrides.min_influence && !(*overrides.min_influence >= 0.0 && *overrides.min_influence <= 1.0)) {
    problem = "--min-influence expects a number from 0 to 1";
    return false;
  }
  if (const auto mode = args.value("--mode")) {
    engine::SolveMode parsed;
    if (!engine::parseSolveMode(*mode, parsed)) {
      problem = "--mode expects localized or global, got \"" + *mode + "\"";
      return false;
    }
    overrides.mode = parsed;
  }
  if (const auto constraint = args.value("--constraint")) {
    solver::Constraint parsed;
    if (!solver::parseConstraint(*constraint, parsed)) {
      problem = "--constraint expects simplex or box, got \"" + *constraint + "\"";
      return false;
    }
    overrides.constraint = parsed;
  }
  if (const auto regularization = args.value("--regularization")) {
    solver::Regularization parsed;
    if (!solver::parseRegularization(*regularization, parsed)) {
      problem = "--regularization expects relative or absolute, got \"" + *regularization + "\"";
      return false;
    }
    overrides.regularization = parsed;
  }
  return true;
}

} // namespace cli
