#pragma once
// The solver options `retarget` and `batch` share: their names, their help text and their parsing.
#include <set>
#include <string>

#include "arguments.h"
#include "engine/solve/retarget.h"

namespace cli {

// The options that take a value: --mode, --constraint, --damping, --smoothing, --regularization, --min-influence.
const std::set<std::string>& solverOptionNames();

// The help lines of those options (each starting with two spaces, ending with a newline).
extern const char* const kSolverOptionsHelp;

// Reads the solver options into `overrides`; false with `problem` set (naming the option) when one is invalid.
bool parseSolverOptions(const Arguments& args, engine::RetargetOverrides& overrides, std::string& problem);

} // namespace cli
