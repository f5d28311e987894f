#pragma once
// A small command-line parser: positionals and `--name value` / `--flag` options, with errors that name the option.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace cli {

class Arguments {
public:
  // @param[in] args          the words after the subcommand
  // @param[in] with_value    options that take a value ("--out")
  // @param[in] flags         options without a value ("--livelink")
  // @return false with `error()` set for an unknown option or a missing value.
  bool parse(const std::vector<std::string>& args, const std::set<std::string>& with_value,
             const std::set<std::string>& flags);

  const std::vector<std::string>& positionals() const { return positionals_; }
  std::optional<std::string> value(const std::string& name) const;
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  bool help() const { return flag("--help") || flag("-h"); }
  const std::string& error() const { return error_; }

  // Parses a number option; false with `error` set when it is present but not a finite number.
  bool number(const std::string& name, std::optional<double>& out, std::string& error) const;

private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
  std::string error_;
};

} // namespace cli
