#include "take_units.h"

#include <cctype>
#include <string>

namespace engine::detail {

std::optional<double> millimetresPerUnit(std::string_view units) {
  std::string u;
  for (char c : units)
    if (!std::isspace(static_cast<unsigned char>(c)))
      u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto starts = [&](std::string_view prefix) { return u.rfind(prefix, 0) == 0; };
  if (u == "mm" || starts("millimet")) return 1.0;
  if (u == "cm" || starts("centimet")) return 10.0;
  if (u == "dm" || starts("decimet")) return 100.0;
  if (u == "m" || starts("met")) return 1000.0;
  if (u == "in" || u == "inch" || u == "inches") return 25.4;
  return std::nullopt;
}

} // namespace engine::detail
