#include "mask_suggestion_job.h"

#include <chrono>
#include <filesystem>
#include <utility>

#include "engine/mask/marker_region_weights.h"

namespace studio {

std::uint64_t MaskSuggestionJob::start(const engine::Rig& rig, const engine::VertexMaskSampling& sampling,
                                       const engine::MaskSuggestionOptions& options, const MaskReportInputs& report) {
  if (job_.running()) return 0;
  const std::uint64_t generation = ++generation_;
  const bool started = job_.start(
      [rig, sampling, options, report, generation](BackgroundJob<MaskSuggestionResult>::Context&) {
        const auto begin = std::chrono::steady_clock::now();
        MaskSuggestionResult result;
        result.generation = generation;
        result.options = options;
        result.status = engine::suggestMasks(rig, sampling, options, result.suggestion);
        if (result.status) {
          // The report names the suggested regions, without include/exclude lists (they belong to the current
          // names).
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
        return result;
      },
      0.1);
  return started ? generation : 0;
}

} // namespace studio
