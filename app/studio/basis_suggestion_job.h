#pragma once
// BasisSuggestionJob: the Basis panel's "Suggest from take". On a worker thread it runs
// engine::suggestBasisFromTakes (where the actor holds each rig shape in range-of-motion takes), like
// `mocapblend suggest-basis`, so the UI never waits for it.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/project.h"
#include "engine/rig.h"
#include "engine/status.h"
#include "engine/take_basis_suggestion.h"

namespace studio {

struct BasisSuggestionResult {
  engine::Status status;
  std::uint64_t project_revision = 0; // the Document::project_revision the suggestion was made from
  engine::TakeBasisSuggestion suggestion;
};

class BasisSuggestionJob {
public:
  BasisSuggestionJob() = default;
  ~BasisSuggestionJob() { wait(); }
  BasisSuggestionJob(const BasisSuggestionJob&) = delete;
  BasisSuggestionJob& operator=(const BasisSuggestionJob&) = delete;

  // Starts searching `takes` for every rig shape's hold. All inputs are copied.
  // @param[in] project   needs basis.neutral and every face marker's UV
  // @param[in] rig       the project's loaded rig
  // @param[in] takes     >= 1 take files
  // @param[in] revision  stored in the result
  // @return false (nothing started) while a search runs
  bool start(const engine::Project& project, const engine::Rig& rig, const std::vector<std::filesystem::path>& takes,
             std::uint64_t revision);
  bool running() const { return running_.load(); }
  // Fraction done in [0, 1]: 0.1 reading and matching (the engine reports no finer progress), 1 done.
  double progress() const { return progress_.load(); }
  // Blocks (on a condition variable) until the search is done or `seconds` passed. @return true if none runs
  bool wait(double seconds = 1e9);
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(BasisSuggestionResult& out);

private:
  std::thread worker_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{0.0};
  std::mutex mutex_;
  std::condition_variable done_;
  std::optional<BasisSuggestionResult> result_;
};

} // namespace studio
