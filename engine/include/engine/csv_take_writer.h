#pragma once
// writeTakeCsv: writes a Take as CSV (one row per frame).
#include <filesystem>

#include "engine/status.h"
#include "engine/take.h"

namespace engine {

// Writes `take` to `path` through writeFileAtomically in the layout readTakeCsv() reads:
//   # rate=<Hz>            the rate, shortest text that reads back as the same double (so the rate round-trips
//                          exactly and 1-frame takes keep theirs)
//   frame,time,<marker>.x,<marker>.y,<marker>.z,...
//   <first_frame + i>,<i / rate>,<x>,<y>,<z>,...
// Millimetres with 9 significant digits (%.9g, exact float round trip); a missing sample is three empty fields.
// Labels containing a comma, a quote or surrounding spaces are quoted.
//
// @param[in] path  destination .csv file; its folder must exist
// @param[in] take  the take: non-empty labels without line breaks; rate > 0
// @return ok, or a Status naming `path` and the marker whose label cannot be written.
Status writeTakeCsv(const std::filesystem::path& path, const Take& take);

} // namespace engine
