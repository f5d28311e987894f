#pragma once
// Private: locale-free number parsing and printing for the text take formats (std::from_chars / std::to_chars).
#include <cstdint>
#include <string>
#include <string_view>

namespace engine::detail {

// `text` without leading and trailing spaces and tabs.
std::string_view trimBlanks(std::string_view text);

// Parse the whole of `text` (surrounding blanks and one leading '+' allowed); false when it is not a number.
bool parseFloat(std::string_view text, float& value);
bool parseDouble(std::string_view text, double& value);
bool parseInteger(std::string_view text, int64_t& value);

// Appends `value` with 9 significant digits (like %.9g), enough to read back the same float.
void appendFloat9(std::string& out, float value);
// Appends the shortest text that reads back as the same double.
void appendShortest(std::string& out, double value);
// Appends `value` with `digits` significant digits (like %.<digits>g).
void appendGeneral(std::string& out, double value, int digits);
void appendInteger(std::string& out, int64_t value);

// `text` in single quotes for an error message, cut to 40 characters ("'abc'", "'abcd...'").
std::string shownText(std::string_view text);

} // namespace engine::detail
