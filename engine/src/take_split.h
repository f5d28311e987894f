#pragma once
// Private: splitting a text line into fields without allocating (the vector keeps its capacity between lines).
#include <string_view>
#include <vector>

namespace engine::detail {

// Splits `line` at every `separator` into `fields` (views into `line`); an empty line gives one empty field.
inline void splitFields(std::string_view line, char separator, std::vector<std::string_view>& fields) {
  fields.clear();
  size_t begin = 0;
  while (true) {
    const size_t end = line.find(separator, begin);
    if (end == std::string_view::npos) {
      fields.push_back(line.substr(begin));
      return;
    }
    fields.push_back(line.substr(begin, end - begin));
    begin = end + 1;
  }
}

} // namespace engine::detail
