#pragma once
// A subcommand declared once: its name, the words it accepts, its --help text and the function that runs it.
// parseCommand checks the words against the spec, answers --help and reports a bad word, so a command's function
// starts from arguments that passed.
#include <cstddef>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.h"

namespace cli {

using Words = std::vector<std::string>;

// For Positionals::max: no upper limit.
constexpr size_t kAnyCount = std::numeric_limits<size_t>::max();

// How many positionals a command takes, and what it says when given another number.
struct Positionals {
  size_t min = 1; // in [0, max]
  size_t max = 1; // or kAnyCount
  // The error for another number: "<command>: expected <label>", e.g. "one PROJECT", followed by
  // " (see mocapblend <command> --help)" when `points_to_help`.
  std::string_view label{}; // a literal (a std::string here trips GCC 12's -Wmaybe-uninitialized in static init)
  bool points_to_help = false;
};

// One per command_<name>.cpp, at its end (kConvert, kRetarget, ...; command.h lists them). A spec names only the
// fields it needs; every field has a default initializer, so GCC 12 does not warn about the ones left out.
struct CommandSpec {
  std::string name{};        // "convert": `mocapblend convert`, and every error about its words starts "convert: "
  std::string synopsis{};    // the short form `mocapblend --help` lists: "convert TAKE --out FILE.csv|.trc"
  std::string summary{};     // what `mocapblend --help` says of it: one or more lines, without a final newline
  std::string usage{};       // "usage: mocapblend convert ...", one or more lines, without a final newline
  std::string help{};        // printed after the usage and a blank line: what it does, each option; ends in '\n'
  Positionals positionals{}; // how many words that are not options
  std::set<std::string> with_value{}; // options that take a value ("--mode"); --name=value works as well
  std::set<std::string> flags{};      // options without a value ("--write"); --help and -h are always known
  // Options that take a value and must be given, each as the usage writes it ("--out DIR"): without one, the error
  // is "<name>: --out DIR is required".
  std::vector<std::string> required{};
  // Runs the command on arguments that passed this spec; returns the process exit code (command.h).
  int (*run)(const Arguments& args) = nullptr;
};

// What parseCommand found: the arguments to run with, or, without them, the exit code to return at once.
struct ParsedCommand {
  std::optional<Arguments> args; // empty after --help or an error, both already printed
  int exit_code = 0;             // without args: 0 after --help, 1 after an error
};

// Parses a subcommand's words against its spec, in this order: an unknown option or one without its value is an
// error (`mocapblend: error: <name>: <what>` on stderr, exit code 1); then --help or -h prints the usage, a blank
// line and the help on stdout (exit code 0); then a positional count outside [min, max], then a missing required
// option is an error (exit code 1).
// @param[in] spec   the command's spec (positionals.min <= positionals.max)
// @param[in] words  the words after the subcommand's name
// @return the arguments, or no arguments and the exit code
ParsedCommand parseCommand(const CommandSpec& spec, const Words& words);

// The text of `mocapblend --help`: what the tool does, then one entry per command in the given order (its synopsis,
// then its summary in a column), then how to get a command's own help.
std::string toolUsage(const std::vector<const CommandSpec*>& commands);

} // namespace cli
