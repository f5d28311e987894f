#pragma once
// readTake / writeTake: mocap take I/O chosen by file extension.
#include <filesystem>

#include "engine/core/status.h"
#include "engine/io/take.h"

namespace engine {

// Reads a take with the reader for the extension of `path` (case-insensitive): .c3d readC3d(), .trc readTrc(),
// .csv readTakeCsv().
// @param[in]  path  the take file
// @param[out] out   the take (see take.h); untouched when the read fails
// @return ok, or the reader's Status; an unsupported extension is an error naming it.
Status readTake(const std::filesystem::path& path, Take& out);

// Writes `take` with the writer for the extension of `path` (case-insensitive): .c3d writeC3d() with Intel
// float storage, .trc writeTrc(), .csv writeTakeCsv(). Every writer goes through writeFileAtomically.
// @param[in] path  destination file; its folder must exist
// @param[in] take  the take to write
// @return ok, or the writer's Status; an unsupported extension is an error naming it.
Status writeTake(const std::filesystem::path& path, const Take& take);

} // namespace engine
