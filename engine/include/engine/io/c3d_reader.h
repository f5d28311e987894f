#pragma once
// readC3d: reads the 3D point trajectories of a C3D file (https://www.c3d.org) into a Take.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/c3d_processor.h"
#include "engine/io/take.h"

namespace engine {

// What readC3d found in the file besides the take itself; the app may show `warnings` to the user.
struct C3dReadInfo {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool float_storage = false;        // true: IEEE/VAX floats; false: int16 scaled by `scale`
  float scale = 0.0f;                // |point scale| used for int16 storage (mm per count before unit conversion)
  std::string units;                 // POINT:UNITS as stored ("mm", "m", ...), empty when absent
  double millimetres_per_unit = 1.0; // factor applied to every coordinate
  int declared_frames = 0;           // frame count the header (or TRIAL / POINT:FRAMES) declares
  int analog_words_per_frame = 0;    // analog samples interleaved after the points of each frame (skipped)
  std::vector<std::string> warnings; // non-fatal oddities, one sentence each (e.g. a short data block)
};

// Reads the 3D points of the C3D file at `path`; analog data and all other parameter groups are skipped.
//
// Formats: Intel, DEC (VAX F-floating) and MIPS (big-endian) processor types; float storage (point scale < 0) or
// int16 storage (point scale > 0, position = int16 * scale). Positions are converted to millimetres from
// POINT:UNITS ("mm", "cm", "dm", "m", "meters", ...; an unknown unit is taken as mm with a warning).
// A point whose residual word is negative is missing (NaN in all three coordinates).
//
// Where the header and the parameters disagree, the reader behaves like BTK and ezc3d do on the c3d.org samples:
//  - the data layout (points, analog words per frame, float or int) is the one, header or parameters, whose size
//    matches the data block; if both fit, the header's;
//  - the point scale is the header's (POINT:SCALE when the header's is 0);
//  - frames: the header's first/last frame; TRIAL:ACTUAL_START_FIELD/END_FIELD (or POINT:FRAMES) when the header
//    cannot hold the count (last frame 65535) or the TRIAL range is longer;
//  - rate: POINT:RATE, else the header's frame rate;
//  - labels: POINT:LABELS, then LABELS2, LABELS3, ... in order; an empty or missing label becomes "uname*<i+1>";
//    a repeated label gets "_2", "_3", ... appended so that every label is unique.
// A data block that ends exactly on a frame boundary before the declared last frame (ezc3d's Optotrak.c3d) gives
// a take with the frames present and a warning; one that ends inside a frame is an error (a truncated file).
//
// @param[in]  path  the .c3d file
// @param[out] out   the take: labels, rate (Hz, > 0), first_frame (the file's number of frame 0), positions
//                   (3*#markers by #frames, mm, NaN = missing). Untouched when the read fails.
// @param[out] info  optional: format details and warnings (may be nullptr)
// @return ok, or a Status naming `path` that says what is wrong and where (byte offset, parameter, values).
Status readC3d(const std::filesystem::path& path, Take& out, C3dReadInfo* info = nullptr);

} // namespace engine
