#pragma once
// readTakeCsv: reads a take from the project's CSV layout (see writeTakeCsv).
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace engine {

// Reads the CSV take at `path`:
//   frame,time,<marker>.x,<marker>.y,<marker>.z,...   header (a field may be "quoted", "" for a quote)
//   <frame>,<time>,<x>,<y>,<z>,...                    one row per frame, millimetres, empty field = missing
// Comment lines start with '#', before the header or among and after the rows; "# rate=<Hz>" is one (older files
// begin with it). rate = that comment when present, else (#rows - 1) / (t_last - t_first) from the time column (the
// same as 1 / (t1 - t0) for evenly spaced times, less sensitive to rounding), taken as the nearest multiple of
// 1e-6 Hz when within 1e-10 of it (so 60 or 59.94 written with rounded times read back exactly). The frame column
// is informational: frame 0 of the take is the first row whatever its number (files written before frames were
// 0-based start at 1); first_frame = the first row's frame.
// A marker with any empty coordinate is missing (NaN in all three). Every row must have the header's field count.
// Parsing uses std::from_chars on a buffered line reader.
//
// @param[in]  path  the .csv file
// @param[out] out   the take; untouched when the read fails
// @return ok, or a Status naming `path` with the line and column of the problem and the offending text.
Status readTakeCsv(const std::filesystem::path& path, Take& out);

} // namespace engine
