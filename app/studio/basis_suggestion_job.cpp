#include "basis_suggestion_job.h"

#include <chrono>
#include <utility>

#include "engine/retarget.h"

namespace studio {

bool BasisSuggestionJob::start(const engine::Project& project, const engine::Rig& rig,
                               const std::vector<std::filesystem::path>& takes, std::uint64_t revision) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  progress_ = 0.1;
  worker_ = std::thread([this, project, rig, takes, revision] {
    BasisSuggestionResult result;
    result.project_revision = revision;
    engine::TakeCache cache;
    result.status = engine::suggestBasisFromTakes(project, rig, takes, {}, cache, result.suggestion);
    progress_ = 1.0;
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    running_ = false;
    done_.notify_all();
  });
  return true;
}

bool BasisSuggestionJob::wait(double seconds) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return !running_.load(); });
  }
  if (!running_ && worker_.joinable()) worker_.join();
  return !running_;
}

bool BasisSuggestionJob::takeResult(BasisSuggestionResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return false;
  out = std::move(*result_);
  result_.reset();
  return true;
}

} // namespace studio
