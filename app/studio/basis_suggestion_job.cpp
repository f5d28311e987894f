#include "basis_suggestion_job.h"

#include "engine/solve/retarget.h"

namespace studio {

bool BasisSuggestionJob::start(const engine::Project& project, const engine::Rig& rig,
                               const std::vector<std::filesystem::path>& takes, std::uint64_t revision) {
  return job_.start(
      [project, rig, takes, revision](BackgroundJob<BasisSuggestionResult>::Context&) {
        BasisSuggestionResult result;
        result.project_revision = revision;
        engine::TakeCache cache;
        result.status = engine::suggestBasisFromTakes(project, rig, takes, {}, cache, result.suggestion);
        return result;
      },
      0.1);
}

} // namespace studio
