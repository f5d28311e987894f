#pragma once
// The subcommands of `mocapblend`, one file each (command_<name>.cpp), each declared by a CommandSpec
// (command_spec.h) that main.cpp looks up by name. A command's run returns the process exit code: 0 on success, 1 on
// bad input (after printing one line `mocapblend: error: <file>: <what is wrong>` to stderr).
#include <string>

#include "command_spec.h"
#include "engine/core/status.h"

namespace cli {

// Each defined at the end of its command_<name>.cpp.
extern const CommandSpec kRetarget, kMarkerWeights, kConvert, kPlaceMarkers, kInfo, kMakeSample, kExportRig,
    kExportMasks, kImportMasks, kBatch, kSuggestBasis, kSuggestMasks;

// Prints `mocapblend: error: <text>` and returns 1.
int fail(const std::string& text);
int fail(const engine::Status& status);
void warn(const std::string& text);

// Test hook for the catch-alls: throws std::runtime_error when the environment variable MOCAPBLEND_TEST_FAULT
// equals `where` ("main", or "batch:<take file name>"); does nothing otherwise (and in normal use).
void testFault(const std::string& where);

} // namespace cli
