#pragma once
// writeTrc: writes a Take as a TRC marker file.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace engine {

// Writes `take` to `path` in the TRC layout readTrc() reads (PathFileType 4, tab-separated, LF line ends,
// Units mm, DataRate = CameraRate = OrigDataRate = take.rate, Frame# = first_frame + i, Time = i / rate), through
// writeFileAtomically. Coordinates have 9 significant digits (%.9g), so readTrc() gives back the same floats;
// a missing sample (any NaN coordinate) is three empty fields. The rate is printed with the shortest text that
// reads back as the same double.
//
// @param[in] path  destination .trc file; its folder must exist
// @param[in] take  the take: non-empty labels without tabs, line breaks or surrounding spaces; rate > 0
// @return ok, or a Status naming `path` and the marker whose label or value cannot be written.
Status writeTrc(const std::filesystem::path& path, const Take& take);

} // namespace engine
