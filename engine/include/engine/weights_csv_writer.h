#pragma once
// Writing solved weights that are already in memory as the weight CSV of retargetToCsv() (for `batch`, which solves a
// take once and writes several formats from it).
#include <filesystem>

#include "engine/status.h"
#include "engine/take_weights.h"

namespace engine {

// Writes `frame,time,<region>/<shape>,...`, one row per frame (0-based frame index, time = index / rate), shortest
// round-trip digits: byte for byte what retargetToCsv() writes for the same solve. Atomic.
// @return ok, or a failure naming `path` (write error); on failure the old file is untouched.
Status writeWeightsCsv(const std::filesystem::path& path, const TakeWeights& weights);

} // namespace engine
