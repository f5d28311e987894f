#include "take_text_numbers.h"

#include <charconv>
#include <system_error>

#include "engine/core/printable.h"

namespace engine::detail {

namespace {

std::string_view numberText(std::string_view text) {
  text = trimBlanks(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  return text;
}

template <typename T>
bool parseWhole(std::string_view text, T& value) {
  text = numberText(text);
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

} // namespace

std::string_view trimBlanks(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool parseFloat(std::string_view text, float& value) {
  return parseWhole(text, value);
}
bool parseDouble(std::string_view text, double& value) {
  return parseWhole(text, value);
}
bool parseInteger(std::string_view text, int64_t& value) {
  return parseWhole(text, value);
}

void appendFloat9(std::string& out, float value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 9);
  out.append(text, result.ptr);
}

void appendShortest(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

void appendGeneral(std::string& out, double value, int digits) {
  char text[48];
  const auto result = std::to_chars(text, text + sizeof text, value, std::chars_format::general, digits);
  out.append(text, result.ptr);
}

void appendInteger(std::string& out, int64_t value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

std::string shownText(std::string_view text) {
  std::string out;
  out.reserve(48);
  out += '\'';
  // control characters and invalid UTF-8 (also a sequence cut at 40 bytes) are spelled out as \xNN
  out.append(printable(text.substr(0, 40)));
  if (text.size() > 40) out += "...";
  out += '\'';
  return out;
}

} // namespace engine::detail
