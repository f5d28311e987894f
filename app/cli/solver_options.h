#pragma once
// The solver options `retarget` and `batch` share: their names, their help text and their parsing.
#include <set>
#include <string>

#include "arguments.h"
#include "engine/solve/retarget.h"

namespace cli {

// `names` and the solver options that take a value: --mode, --constraint, --damping, --smoothing,
// --regularization, --min-influence (for CommandSpec::with_value).
std::set<std::string> withSolverOptions(std::set<std::string> names);

// The help lines of those options (each starting with two spaces, ending with a newline).
extern const char* const kSolverOptionsHelp;

// A command's help text with the solver options' lines between `before` and `after` (for CommandSpec::help).
std::string withSolverOptionsHelp(const std::string& before, const std::string& after);

// Reads the solver options into `overrides`; false with `problem` set (naming the option) when one is invalid.
bool parseSolverOptions(const Arguments& args, engine::RetargetOverrides& overrides, std::string& problem);

} // namespace cli
