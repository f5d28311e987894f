#pragma once
// MaskAutosave: writes a mask recovery file (engine::writeMaskRecovery) on a worker thread, so autosaving a large
// mask set never stalls a UI frame. The masks are copied on the UI thread when the write starts.
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/core/status.h"
#include "engine/mask/mask_set.h"

namespace studio {

class MaskAutosave {
public:
  MaskAutosave() = default;
  ~MaskAutosave() { wait(); }
  MaskAutosave(const MaskAutosave&) = delete;
  MaskAutosave& operator=(const MaskAutosave&) = delete;

  // Starts writing a copy of `masks` to `file` for `project`. @return false (nothing started) while a write runs
  bool start(const std::filesystem::path& file, const std::filesystem::path& project, const engine::MaskSet& masks);
  bool running() const { return running_.load(); }
  // Blocks until the running write is done (a no-op when none runs).
  void wait();
  // The status of the last finished write, once. @return nothing if no write finished since the last call
  std::optional<engine::Status> takeResult();

private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::mutex mutex_;
  std::optional<engine::Status> result_;
};

} // namespace studio
