#include "engine/io/input_file.h"

#include <cerrno>
#include <cstring>

namespace engine {

InputFile inputFile(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  InputFile result;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    result.error = "no such file";
  } else if (ec) {
    result.error = "cannot read: " + ec.message();
  } else if (status.type() == fs::file_type::directory) {
    result.error = "is a directory, not a file";
  } else if (status.type() != fs::file_type::regular) {
    result.error = "is not a regular file (a FIFO, socket or device); readers take regular files only";
  } else {
    result.size = fs::file_size(path, ec);
    if (ec) result.error = "cannot read the file size: " + ec.message();
  }
  return result;
}

std::string systemReason() {
  const int code = errno;
  return code == 0 ? std::string("unknown reason") : std::string(std::strerror(code));
}

} // namespace engine
