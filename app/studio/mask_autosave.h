#pragma once
// MaskAutosave: writes a mask recovery file (engine::writeMaskRecovery) on a worker thread (a BackgroundJob), so
// autosaving a large mask set never stalls a UI frame. The masks are copied on the UI thread when the write starts.
#include <filesystem>
#include <optional>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/mask/mask_set.h"

namespace studio {

class MaskAutosave {
public:
  // Starts writing a copy of `masks` to `file` for `project`. @return false (nothing started) while a write runs
  bool start(const std::filesystem::path& file, const std::filesystem::path& project, const engine::MaskSet& masks);
  bool running() const { return job_.running(); }
  // Blocks (on a condition variable) until the running write is done or `seconds` passed (at once when none runs).
  // @return true if no write runs any more
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }
  // The status of the last finished write (naming the recovery file when it failed), once. @return nothing if no
  // write finished since the last call
  std::optional<engine::Status> takeResult();

private:
  BackgroundJob<engine::Status> job_;
};

} // namespace studio
