#pragma once
// BasisSuggestionJob: the Basis panel's "Suggest from take". On a worker thread it runs
// engine::suggestBasisFromTakes (where the actor holds each rig shape in range-of-motion takes), like
// `mocapblend suggest-basis`, so the UI never waits for it.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/suggest/take_basis_suggestion.h"

namespace studio {

struct BasisSuggestionResult {
  engine::Status status;
  std::uint64_t project_revision = 0; // the Document::project_revision the suggestion was made from
  engine::TakeBasisSuggestion suggestion;
};

class BasisSuggestionJob {
public:
  // Starts searching `takes` for every rig shape's hold. All inputs are copied.
  // @param[in] project   needs basis.neutral and every face marker's UV
  // @param[in] rig       the project's loaded rig
  // @param[in] takes     >= 1 take files
  // @param[in] revision  stored in the result
  // @return false (nothing started) while a search runs
  bool start(const engine::Project& project, const engine::Rig& rig, const std::vector<std::filesystem::path>& takes,
             std::uint64_t revision);
  bool running() const { return job_.running(); }
  // Fraction done in [0, 1]: 0.1 reading and matching (the engine reports no finer progress), 1 done.
  double progress() const { return job_.progress(); }
  // Blocks (on a condition variable) until the search is done or `seconds` passed. @return true if none runs
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(BasisSuggestionResult& out) { return job_.takeResult(out); }

private:
  BackgroundJob<BasisSuggestionResult> job_;
};

} // namespace studio
