#include "take_preview.h"

#include <utility>

#include "engine/io/take_io.h"
#include "ui_wake.h"

namespace studio {

void TakePreview::request(const std::filesystem::path& path) {
  if (path.empty() || running_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.count(path) != 0) return;
    entries_[path] = Entry{};
  }
  if (worker_.joinable()) worker_.join();
  running_ = true;
  worker_ = std::thread([this, path] {
    auto take = std::make_unique<engine::Take>();
    engine::Status status = engine::readTake(path, *take);
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& entry = entries_[path];
    entry.status = std::move(status);
    if (entry.status) entry.take = std::move(take);
    entry.done = true;
    running_ = false;
    wakeUi(); // the loop may sleep in glfwWaitEvents
  });
}

const engine::Take* TakePreview::get(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(path);
  return it != entries_.end() && it->second.done ? it->second.take.get() : nullptr;
}

std::string TakePreview::error(const std::filesystem::path& path) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(path);
  return it != entries_.end() && it->second.done && !it->second.status ? it->second.status.text() : std::string();
}

void TakePreview::wait() {
  if (worker_.joinable()) worker_.join();
}

void TakePreview::clear() {
  wait();
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
}

} // namespace studio
