#include "engine/atomic_file.h"

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace engine {

Status writeFileAtomically(const std::filesystem::path& path, const std::function<std::string(std::ostream&)>& write,
                           bool binary) {
  namespace fs = std::filesystem;
  // The temporary file sits in the same folder so that the final rename cannot cross file systems.
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  std::string problem;
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) return Status::failure(path.string(), "cannot open for writing");
    problem = write(out);
    out.flush();
    if (problem.empty() && !out) problem = "write failed (disk full?)";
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

}  // namespace engine
