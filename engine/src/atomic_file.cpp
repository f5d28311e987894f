#include "engine/io/atomic_file.h"

#include <cerrno>
#include <fstream>
#include <system_error>
#include <unistd.h>

#include "engine/io/file_transaction.h"
#include "engine/io/input_file.h"

namespace engine {

Status writeFileAtomically(const std::filesystem::path& path, const std::function<std::string(std::ostream&)>& write,
                           bool binary) {
  namespace fs = std::filesystem;
  // The temporary file sits in the same folder so that the final rename cannot cross file systems.
  // what killed runs left beside it (a stale `*.tmp-<pid>`, a half-committed set) is cleaned up first
  recoverFolder(path.parent_path());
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
  // durable before it replaces the old file: after a crash the name holds the old bytes or all the new ones
  if (problem.empty()) {
    testWriteDelay();
    if (Status s = syncPath(tmp); !s) problem = s.message;
  }
  if (problem.empty()) {
    fs::rename(tmp, path, ec);
    if (ec) problem = "cannot replace the file: " + ec.message();
  }
  if (!problem.empty()) {
    fs::remove(tmp, ec);
    return Status::failure(path.string(), problem);
  }
  (void)syncPath(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  return Status::success();
}

std::string writeFailure() {
  return "write failed: " + systemReason();
}

} // namespace engine
