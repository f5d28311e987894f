#include "engine/mask/region_side.h"

#include <cctype>
#include <vector>

namespace engine {

FaceSide regionSide(const std::string& region_name) {
  std::vector<std::string> words(1);
  for (size_t i = 0; i < region_name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(region_name[i]);
    if (!std::isalnum(c)) {
      words.emplace_back();
      continue;
    }
    const bool camel_break = i > 0 && std::isupper(c) && std::islower(static_cast<unsigned char>(region_name[i - 1]));
    if (camel_break) words.emplace_back();
    words.back().push_back(static_cast<char>(std::tolower(c)));
  }
  bool left = false, right = false;
  for (const auto& w : words) {
    left = left || w == "left" || w == "l";
    right = right || w == "right" || w == "r";
  }
  if (left == right) return FaceSide::none;
  return left ? FaceSide::left : FaceSide::right;
}

} // namespace engine
