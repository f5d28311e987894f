#pragma once
// writeC3d: writes a Take as a C3D file (3D points only, no analog channels).
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/c3d_processor.h"
#include "engine/io/take.h"

namespace engine {

// How writeC3d stores the take.
struct C3dWriteOptions {
  C3dProcessor processor = C3dProcessor::kIntel; // byte order and float format of the whole file
  bool float_storage = true;                     // true: floats (exact); false: int16 scaled by `int_scale`
  float int_scale = 0.1f; // int16 storage only: mm per count (> 0); coordinates must lie within +-32767*int_scale
};

// Writes `take` to `path` as a C3D file through writeFileAtomically (the old file survives any failure).
//
// Layout: header block, one parameter section (groups POINT, ANALOG with USED = 0, TRIAL), then the point data;
// POINT:UNITS = "mm", labels split over POINT:LABELS, LABELS2, ... (255 per parameter). A missing sample is
// written as (0, 0, 0) with residual -1. Takes with more than 65535 frames set the header's last frame to 65535,
// POINT:FRAMES to the count (a float when it exceeds 32767) and TRIAL:ACTUAL_START_FIELD/END_FIELD exactly.
// Round trip: readC3d(writeC3d(take)) gives the same positions bit for bit with float storage, within int_scale/2
// with int16 storage; missing stays missing (a sample with any NaN coordinate is written as missing).
//
// @param[in] path     destination .c3d file; its folder must exist
// @param[in] take     the take: labels of at most 255 bytes, rate > 0, first_frame >= 0, finite or NaN positions
// @param[in] options  processor type and storage
// @return ok, or a Status naming `path` that says which value cannot be stored (marker, frame, value).
Status writeC3d(const std::filesystem::path& path, const Take& take, const C3dWriteOptions& options = {});

} // namespace engine
