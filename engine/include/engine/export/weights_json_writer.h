#pragma once
// Writing solved weights with their metadata as JSON (format "mocapblend-weights", version 1; the schema is in
// docs/EXPORT_FORMATS.md).
#include <filesystem>
#include <optional>
#include <string>

#include "engine/core/status.h"
#include "engine/export/key_reduction.h"
#include "engine/solve/take_weights.h"

namespace engine {

// Writes the weights JSON atomically: project, take, rate, first frame, frame count, mode, solver settings, regions,
// shapes, the unsolved frames and the solve summary, then one curve per (region, shape) pair, region-major, named as
// allRegionShapeTargets() names them. Each curve holds "values", one per frame; with a tolerance it holds the kept
// keys only, as "frames" (0-based frame indices, ascending, first and last included) and "values" (reduceKeys()).
// Numbers are written with shortest round-trip digits, so a reader gets back the solver's doubles exactly.
//
// @param[in]  path       destination; its folder must exist
// @param[in]  weights    the solved take
// @param[in]  tolerance  key reduction, >= 0; none: every frame
// @param[out] keys       optional: keys kept and keys in total
// @return ok, or a failure naming `path`: a non-finite weight (naming the curve and the frame) or a write error;
//         on failure the old file is untouched.
Status writeWeightsJson(const std::filesystem::path& path, const TakeWeights& weights,
                        std::optional<double> tolerance = std::nullopt, KeyCount* keys = nullptr);

} // namespace engine
