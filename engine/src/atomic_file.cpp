#include "engine/atomic_file.h"

#include <cerrno>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include "engine/input_file.h"

namespace engine {

Status writeFileAtomically(const std::filesystem::path& path, const std::function<std::string(std::ostream&)>& write,
                           bool binary) {
  namespace fs = std::filesystem;
  // The temporary file sits in the same folder so that the final rename cannot cross file systems.
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::string problem;
  {
    errno = 0;
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    // the reason (read-only file system, permission denied, no such folder) is what the user can act on
    if (!out) return Status::failure(path.string(), "cannot open for writing: " + systemReason());
    problem = write(out);
    out.flush();
    if (problem.empty() && !out) problem = writeFailure();
    out.close();
    if (problem.empty() && !out) problem = "write failed when closing the file: " + systemReason();
  }
  std::error_code ec;
  if (problem.empty()) {
    fs::rename(tmp, path, ec);
    if (ec) problem = "cannot replace the file: " + ec.message();
  }
  if (!problem.empty()) {
    fs::remove(tmp, ec);
    return Status::failure(path.string(), problem);
  }
  return Status::success();
}

std::string writeFailure() {
  return "write failed: " + systemReason();
}

}  // namespace engine
