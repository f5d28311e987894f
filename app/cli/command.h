#pragma once
// The subcommands of `mocapblend`. Each returns the process exit code: 0 on success, 1 on bad input (after printing
// one line `mocapblend: error: <file>: <what is wrong>` to stderr).
#include <string>
#include <vector>

#include "engine/core/status.h"

namespace cli {

using Words = std::vector<std::string>;

int runRetarget(const Words& args);
int runMarkerWeights(const Words& args);
int runConvert(const Words& args);
int runPlaceMarkers(const Words& args);
int runInfo(const Words& args);
int runMakeSample(const Words& args);
int runExportRig(const Words& args);
int runExportMasks(const Words& args);
int runImportMasks(const Words& args);
int runBatch(const Words& args);
int runSuggestBasis(const Words& args);
int runSuggestMasks(const Words& args);

// Prints `mocapblend: error: <text>` and returns 1.
int fail(const std::string& text);
int fail(const engine::Status& status);
void warn(const std::string& text);

// Test hook for the catch-alls: throws std::runtime_error when the environment variable MOCAPBLEND_TEST_FAULT
// equals `where` ("main", or "batch:<take file name>"); does nothing otherwise (and in normal use).
void testFault(const std::string& where);

} // namespace cli
