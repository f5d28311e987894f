#include "mask_autosave.h"

#include <utility>

#include "engine/mask/mask_recovery.h"
#include "ui_wake.h"

namespace studio {

bool MaskAutosave::start(const std::filesystem::path& file, const std::filesystem::path& project,
                         const engine::MaskSet& masks) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  worker_ = std::thread([this, file, project, copy = masks] {
    engine::Status status = engine::writeMaskRecovery(file, project, copy);
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(status);
    running_ = false;
    wakeUi(); // the loop may sleep in glfwWaitEvents
  });
  return true;
}

void MaskAutosave::wait() {
  if (worker_.joinable()) worker_.join();
}

std::optional<engine::Status> MaskAutosave::takeResult() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<engine::Status> out = std::move(result_);
  result_.reset();
  return out;
}

} // namespace studio
