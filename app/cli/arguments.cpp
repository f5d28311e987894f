#include "arguments.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace cli {

bool Arguments::parse(const std::vector<std::string>& args, const std::set<std::string>& with_value,
                      const std::set<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    std::string word = args[i];
    if (word == "--help" || word == "-h") {
      flags_.insert("--help");
      continue;
    }
    if (word.size() > 1 && word[0] == '-' && !(word.size() > 1 && (std::isdigit(word[1]) || word[1] == '.'))) {
      // --name=value is accepted as well as --name value
      std::string inline_value;
      bool has_inline = false;
      if (const auto eq = word.find('='); eq != std::string::npos) {
        inline_value = word.substr(eq + 1);
        word = word.substr(0, eq);
        has_inline = true;
      }
      if (with_value.count(word)) {
        if (has_inline) {
          values_[word] = inline_value;
        } else if (i + 1 < args.size()) {
          values_[word] = args[++i];
        } else {
          error_ = word + " needs a value";
          return false;
        }
      } else if (flags.count(word) && !has_inline) {
        flags_.insert(word);
      } else {
        error_ = "unknown option " + word;
        return false;
      }
      continue;
    }
    positionals_.push_back(word);
  }
  return true;
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

bool Arguments::number(const std::string& name, std::optional<double>& out, std::string& error) const {
  const auto text = value(name);
  if (!text) return true;
  double parsed = 0.0;
  const auto result = std::from_chars(text->data(), text->data() + text->size(), parsed);
  if (result.ec != std::errc() || result.ptr != text->data() + text->size() || !std::isfinite(parsed)) {
    error = name + " expects a number, got \"" + *text + "\"";
    return false;
  }
  out = parsed;
  return true;
}

} // namespace cli
