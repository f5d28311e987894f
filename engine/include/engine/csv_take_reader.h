#pragma once
// readTakeCsv: reads a take from the project's CSV layout (see writeTakeCsv).
#include <filesystem>

#include "engine/status.h"
#include "engine/take.h"

namespace engine {

// Reads the CSV take at `path`:
//   # rate=<Hz>                                       optional comment lines start with '#'
//   frame,time,<marker>.x,<marker>.y,<marker>.z,...   header (a field may be "quoted", "" for a quote)
//   <frame>,<time>,<x>,<y>,<z>,...                    one row per frame, millimetres, empty field = missing
// rate = the "# rate=" comment when present, else (#rows - 1) / (t_last - t_first) from the time column (the same
// as 1 / (t1 - t0) for evenly spaced times, less sensitive to rounding). first_frame = the first row's frame.
// A marker with any empty coordinate is missing (NaN in all three). Every row must have the header's field count.
// Parsing uses std::from_chars on a buffered line reader.
//
// @param[in]  path  the .csv file
// @param[out] out   the take; untouched when the read fails
// @return ok, or a Status naming `path` with the line and column of the problem and the offending text.
Status readTakeCsv(const std::filesystem::path& path, Take& out);

} // namespace engine
