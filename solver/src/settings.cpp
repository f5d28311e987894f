#include "solver/settings.h"

#include <cmath>

namespace solver {

const char* constraintName(Constraint c) {
  return c == Constraint::simplex ? "simplex" : "box";
}

bool parseConstraint(const std::string& text, Constraint& out) {
  if (text == "simplex") {
    out = Constraint::simplex;
    return true;
  }
  if (text == "box") {
    out = Constraint::box;
    return true;
  }
  return false;
}

const char* regularizationName(Regularization r) {
  return r == Regularization::relative ? "relative" : "absolute";
}

bool parseRegularization(const std::string& text, Regularization& out) {
  if (text == "relative") {
    out = Regularization::relative;
    return true;
  }
  if (text == "absolute") {
    out = Regularization::absolute;
    return true;
  }
  return false;
}

std::vector<std::string> validateSettings(const Settings& settings) {
  std::vector<std::string> problems;
  auto check_weight = [&](const char* name, double value) {
    if (!std::isfinite(value) || value < 0.0)
      problems.push_back(std::string(name) + " must be finite and >= 0, got " + std::to_string(value));
  };
  check_weight("damping", settings.damping);
  check_weight("smoothing", settings.smoothing);
  if (settings.max_iterations < 0)
    problems.push_back("max_iterations must be >= 0 (0 = automatic), got " + std::to_string(settings.max_iterations));
  if (settings.constraint != Constraint::simplex && settings.constraint != Constraint::box)
    problems.push_back("constraint must be simplex or box");
  if (settings.regularization != Regularization::absolute && settings.regularization != Regularization::relative)
    problems.push_back("regularization must be absolute or relative");
  return problems;
}

} // namespace solver
