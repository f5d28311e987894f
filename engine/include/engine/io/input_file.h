#pragma once
// inputFile: checks that a path names a regular file before a reader opens it, so that a folder gets a clear
// message and a FIFO or a device never blocks or streams forever.
#include <cstdint>
#include <filesystem>
#include <string>

namespace engine {

// What `path` is, for a reader: a regular file (size known) or the reason it cannot be read.
struct InputFile {
  std::string error;  // empty when `path` is a readable regular file
  uintmax_t size = 0; // bytes, when error is empty
};

// Checks `path` without opening it (stat only; a FIFO is never opened). Errors read "no such file",
// "is a directory", "is not a regular file (a FIFO, socket or device)" or "cannot read: <reason>".
//
// @param[in] path  the file a reader is about to open (symlinks are followed)
// @return the size, or the error text (without the path; callers put it in a Status)
InputFile inputFile(const std::filesystem::path& path);

// The text of the current errno (strerror), for "cannot open for writing: <reason>" messages.
std::string systemReason();

} // namespace engine
