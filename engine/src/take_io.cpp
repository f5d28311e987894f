#include "engine/io/take_io.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "engine/io/c3d_reader.h"
#include "engine/io/c3d_writer.h"
#include "engine/io/csv_take_reader.h"
#include "engine/io/csv_take_writer.h"
#include "engine/io/trc_reader.h"
#include "engine/io/trc_writer.h"

namespace engine {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

Status unsupported(const std::filesystem::path& path, const std::string& extension) {
  return Status::failure(path.string(), (extension.empty() ? std::string("no file extension")
                                                           : "unsupported take file extension '" + extension + "'") +
                                            " (expected .c3d, .trc or .csv)");
}

} // namespace

Status readTake(const std::filesystem::path& path, Take& out) {
  const std::string extension = lowerExtension(path);
  if (extension == ".c3d") return readC3d(path, out);
  if (extension == ".trc") return readTrc(path, out);
  if (extension == ".csv") return readTakeCsv(path, out);
  return unsupported(path, extension);
}

Status writeTake(const std::filesystem::path& path, const Take& take) {
  const std::string extension = lowerExtension(path);
  if (extension == ".c3d") return writeC3d(path, take, C3dWriteOptions{});
  if (extension == ".trc") return writeTrc(path, take);
  if (extension == ".csv") return writeTakeCsv(path, take);
  return unsupported(path, extension);
}

} // namespace engine
