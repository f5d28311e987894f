#include "command_spec.h"

#include <cassert>
#include <cstdio>
#include <sstream>
#include <utility>

#include "command.h"

namespace cli {
namespace {

// "--out" of "--out DIR".
std::string optionName(const std::string& required) {
  return required.substr(0, required.find(' '));
}

} // namespace

ParsedCommand parseCommand(const CommandSpec& spec, const Words& words) {
  assert(spec.positionals.min <= spec.positionals.max && "a positional count the command can be given");
  assert(!spec.help.empty() && spec.help.back() == '\n' && "the help text ends its last line");
  // a required option is known like any other that takes a value; only its absence is checked apart, last
  std::set<std::string> with_value = spec.with_value;
  for (const std::string& required : spec.required)
    with_value.insert(optionName(required));
  Arguments args;
  if (!args.parse(words, with_value, spec.flags)) return {std::nullopt, fail(spec.name + ": " + args.error())};
  // --help before the count: `mocapblend convert --help` needs no TAKE
  if (args.help()) {
    std::printf("%s\n\n%s", spec.usage.c_str(), spec.help.c_str());
    return {std::nullopt, 0};
  }
  const size_t count = args.positionals().size();
  if (count < spec.positionals.min || count > spec.positionals.max) {
    std::string error = spec.name + ": expected ";
    error += spec.positionals.label;
    if (spec.positionals.points_to_help) error += " (see mocapblend " + spec.name + " --help)";
    return {std::nullopt, fail(error)};
  }
  for (const std::string& required : spec.required)
    if (!args.value(optionName(required))) return {std::nullopt, fail(spec.name + ": " + required + " is required")};
  return {std::move(args), 0};
}

std::string toolUsage(const std::vector<const CommandSpec*>& commands) {
  // The summaries start in one column; a synopsis too long for it is followed by two spaces instead.
  constexpr size_t kSummaryColumn = 38;
  std::string text = "usage: mocapblend <command> [options]\n\nTurns facial mocap takes into localized blendshape "
                     "weights.\n\ncommands:\n";
  for (const CommandSpec* spec : commands) {
    std::string entry = "  " + spec->synopsis;
    entry.append(entry.size() + 2 <= kSummaryColumn ? kSummaryColumn - entry.size() : 2, ' ');
    // a summary's later lines start in the summary column too
    std::istringstream lines(spec->summary);
    bool first = true;
    for (std::string line; std::getline(lines, line); first = false)
      entry += (first ? "" : std::string(kSummaryColumn, ' ')) + line + '\n';
    text += entry;
  }
  text += "\n";
  text += "  mocapblend <command> --help         options of one command\n";
  text += "  mocapblend --version\n";
  return text;
}

} // namespace cli
