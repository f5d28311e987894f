#pragma once
// Private: the data rows that the CSV and TRC take writers share. Both write `frame<sep>time` and then x, y, z per
// marker, with an empty field for each axis of a missing marker; only the separator and the time's digits differ.
#include <ostream>
#include <string>

#include "engine/io/take.h"

namespace engine::detail {

// What stops `take` from being written as text rows: "" or the problem (the positions do not hold 3 rows per label,
// or the rate is not a positive finite number). Label rules differ by format and are checked by each writer.
std::string takeRowsProblem(const Take& take);

// Appends the row of take frame `frame` (0-based; the row is numbered first_number + frame), ending in '\n'.
// @param[in] separator     ',' (CSV) or '\t' (TRC)
// @param[in] time_digits   significant digits of the time column
// @param[in] first_number  the number of frame 0's row: 0 (CSV) or the take's first_frame (TRC's Frame#)
void appendTakeRow(std::string& text, const Take& take, int64_t frame, char separator, int time_digits,
                   int64_t first_number);

// Writes every row to `stream`, flushed about every megabyte after whatever `text` already holds (the header).
// @return "" or the problem ("write failed at frame N")
std::string writeTakeRows(std::ostream& stream, std::string& text, const Take& take, char separator, int time_digits,
                          int64_t first_number);

} // namespace engine::detail
