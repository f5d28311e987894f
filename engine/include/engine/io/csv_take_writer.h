#pragma once
// writeTakeCsv: writes a Take as CSV (one row per frame).
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace engine {

// Writes `take` to `path` through writeFileAtomically in the layout readTakeCsv() reads:
//   frame,time,<marker>.x,<marker>.y,<marker>.z,...   the header, on the first line
//   <i>,<i / rate>,<x>,<y>,<z>,...                    frame i, 0-based (take.first_frame is not written)
//   # rate=<Hz>                                       only for a take of fewer than 2 frames, whose time column
//                                                     cannot give the rate (shortest text of the double)
// Times with 12 significant digits, millimetres with 9 (%.9g, exact float round trip); a missing sample is three
// empty fields.
// Labels containing a comma, a quote or surrounding spaces are quoted.
//
// @param[in] path  destination .csv file; its folder must exist
// @param[in] take  the take: non-empty labels without line breaks; rate > 0
// @return ok, or a Status naming `path` and the marker whose label cannot be written.
Status writeTakeCsv(const std::filesystem::path& path, const Take& take);

} // namespace engine
