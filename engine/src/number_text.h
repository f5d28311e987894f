#pragma once
// Numbers as text for the exporters: shortest round-trip digits, so a reader gets back the exact double.
#include <charconv>
#include <string>
#include <system_error>

namespace engine {

// Appends `value` with the fewest digits that read back as the same double. `fixed` never uses an exponent
// (for readers such as Maya's .anim parser that only understand digits, '-' and '.'); -0 is written as 0.
inline void appendNumber(std::string& out, double value, bool fixed = false) {
  if (value == 0.0) value = 0.0; // drops the sign of -0
  char buffer[400];              // a fixed double needs at most ~330 characters (denormals)
  const auto result = fixed ? std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed)
                            : std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

} // namespace engine
