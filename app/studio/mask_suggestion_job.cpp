#include "mask_suggestion_job.h"

#include <chrono>
#include <filesystem>
#include <utility>

#include "engine/marker_region_weights.h"
#include "ui_wake.h"

namespace studio {

std::uint64_t MaskSuggestionJob::start(const engine::Rig& rig, const engine::VertexMaskSampling& sampling,
                                       const engine::MaskSuggestionOptions& options, const MaskReportInputs& report) {
  if (running_) return 0;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  progress_ = 0.1;
  const std::uint64_t generation = ++generation_;
  worker_ = std::thread([this, rig, sampling, options, report, generation] {
    const auto begin = std::chrono::steady_clock::now();
    MaskSuggestionResult result;
    result.generation = generation;
    result.options = options;
    result.status = engine::suggestMasks(rig, sampling, options, result.suggestion);
    if (result.status) {
      // The report names the suggested regions, without include/exclude lists (they belong to the current names).
      std::vector<engine::MaskSource> sources;
      for (const engine::SuggestedRegion& region : result.suggestion.regions)
        sources.emplace_back(region.name, std::filesystem::path());
      result.reports = engine::regionReports(rig, sampling, result.suggestion.masks, sources, report.min_influence,
                                             report.marker_names, report.marker_uv);
      // The preview colours the marker dots by what the suggested regions give them, as the report counts them.
      if (!report.marker_names.empty())
        result.marker_weights = engine::markerRegionWeights(rig, result.suggestion.masks, report.marker_uv);
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    progress_ = 1.0;
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    running_ = false;
    done_.notify_all();
    wakeUi(); // the loop may sleep in glfwWaitEvents
  });
  return generation;
}

bool MaskSuggestionJob::wait(double seconds) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return !running_.load(); });
  }
  if (!running_ && worker_.joinable()) worker_.join();
  return !running_;
}

bool MaskSuggestionJob::takeResult(MaskSuggestionResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return false;
  out = std::move(*result_);
  result_.reset();
  return true;
}

} // namespace studio
