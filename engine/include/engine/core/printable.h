#pragma once
// printable: text from a file or a file name made safe to echo in a message (a terminal, a log, a JSON string).
#include <string>
#include <string_view>

namespace engine {

// `text` with every byte that could garble a terminal or is not valid UTF-8 spelled out: control characters
// (0x00-0x1F and 0x7F) and each byte of an invalid or overlong UTF-8 sequence become "\xNN"; valid UTF-8
// (including non-ASCII letters) and a backslash are kept as they are. Idempotent: printable(printable(s)) ==
// printable(s), since the output is printable ASCII and valid UTF-8.
//
// @param[in] text  any bytes (a label from a take, a path, a parser's message)
// @return the text, safe to print on one line
std::string printable(std::string_view text);

// True when `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool isValidUtf8(std::string_view text);

} // namespace engine
