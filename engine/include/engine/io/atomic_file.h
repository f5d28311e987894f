#pragma once
// Atomic file writes: the user's previous file survives any failure (disk full, crash, bad data halfway).
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include "engine/core/status.h"

namespace engine {

// Writes `path` by calling `write` on a stream to a temporary file beside it, then renaming it over `path`.
// @param[in] path   destination file; its folder must exist
// @param[in] write  fills the stream; returns an empty string on success or a message saying what went wrong
// @param[in] binary open the stream in binary mode
// @return ok, or a Status naming `path`; on failure `path` is untouched and no temporary file is left behind.
Status writeFileAtomically(const std::filesystem::path& path, const std::function<std::string(std::ostream&)>& write,
                           bool binary = false);

// "write failed: <strerror(errno)>" ("No space left on device", "File too large"), for a `write` callback to return
// right after its stream fails, while errno still holds the reason.
std::string writeFailure();

} // namespace engine
