#pragma once
// Writing one solved take in the format its file extension names. `retarget`, `batch` and the studio's Export menu
// all come through here, so every output format is available to each, with the same options and the same errors.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"

namespace engine {

class RegionRigCache;

// Options of the output formats (flags of `retarget` and `batch`).
struct TakeOutputOptions {
  bool livelink = false;           // --livelink: .csv in the Live Link Face layout
  std::optional<double> tolerance; // --tolerance X: key reduction for .anim and .json
  // The region rig for the formats that need it (.anim, Live Link, glTF), shared across calls (batch); nullptr loads
  // it per call.
  RegionRigCache* rigs = nullptr;
};

// The extensions `retarget --out` accepts, for messages: ".csv, .glb, ..."
std::string supportedOutputExtensions();

// The file's extension, lower-cased (".CSV" -> ".csv").
std::string lowerExtension(const std::filesystem::path& path);

// Checks that `out`'s extension is a known format and that the options fit it (--livelink only with .csv, ...).
// @return "" or the problem (without the file name)
std::string checkOutput(const std::filesystem::path& out, const TakeOutputOptions& options);

// Solves `take` and writes the result to `out` (atomically) in the format of its extension.
// @param[out] summary   the solve's summary (frames, unsolved frames, residual)
// @param[out] report    an extra line to print on success (a key reduction ratio, ...), or ""
// @param[out] warnings  optional: things the user should know (rig shapes without an ARKit name, ...)
Status writeTakeOutput(const Project& project, const RetargetSetup& setup, const Take& take,
                       const std::string& take_file, const std::filesystem::path& out, const TakeOutputOptions& options,
                       RetargetSummary& summary, std::string& report, const Progress& progress = {},
                       std::vector<std::string>* warnings = nullptr);

// Writes an already solved take to `out` (atomically) in the format of its extension: what writeTakeOutput() does
// after solving, for callers that write several formats from one solve (`batch`).
// @param[out] report    an extra line to print on success, or ""
// @param[out] warnings  optional: things the user should know
Status writeWeightsOutput(const Project& project, const TakeWeights& weights, const std::filesystem::path& out,
                          const TakeOutputOptions& options, std::string& report,
                          std::vector<std::string>* warnings = nullptr);

} // namespace engine
