#pragma once
// readTrc: reads a Motion Analysis / OpenSim TRC marker file into a Take.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace engine {

// Reads the TRC file at `path` ("PathFileType 4 (X/Y/Z)" layout, tab-separated):
//   line 1  PathFileType  4  (X/Y/Z)  <name>
//   line 2  DataRate CameraRate NumFrames NumMarkers Units OrigDataRate ... (names, any order, trailing tabs ok)
//   line 3  the values of line 2
//   line 4  Frame#  Time  <marker 1>  <empty>  <empty>  <marker 2> ...  (names trimmed of spaces)
//   line 5  X1 Y1 Z1 X2 ... (skipped), then optional blank lines
//   rows    <frame>  <time>  x y z  x y z ...
// NumMarkers (line 3) is the marker count: names missing from line 4 become "uname*<i+1>" and fields beyond
// 3*NumMarkers are ignored (BTK's Gait.trc declares 66 markers, names 33 and has data up to column 105).
// An empty field, a field missing at the end of a row or "nan" makes the marker missing (NaN in all three
// coordinates). Repeated names get "_2", "_3", ... appended. Units mm, cm, dm, m are converted to mm (anything
// else is taken as mm). rate = DataRate, else CameraRate, else 1 / (t1 - t0) from the Time column. first_frame
// = Frame# of the first row. Fewer rows than NumFrames is an error (a truncated file); more rows are all read.
// Parsing uses std::from_chars on a buffered line reader: no per-field allocation.
//
// @param[in]  path  the .trc file
// @param[out] out   the take (positions 3*NumMarkers by #rows, mm, NaN = missing); untouched when the read fails
// @return ok, or a Status naming `path` with the line (and column) of the problem and the offending text.
Status readTrc(const std::filesystem::path& path, Take& out);

} // namespace engine
