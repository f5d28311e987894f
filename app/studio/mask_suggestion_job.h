#pragma once
// MaskSuggestionJob: the Regions panel's "Suggest regions...". On a worker thread it runs engine::suggestMasks
// (region masks from the rig's own deformation) and the per-region report (engine::regionReports: the shapes each
// region solves, the markers it weights), like `mocapblend suggest-masks`, so the UI never waits for it (about 1-2 s
// on ICT-FaceKit at 2048^2).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "background_job.h"
#include "engine/core/status.h"
#include "engine/mask/vertex_region_weights.h"
#include "engine/project/rig.h"
#include "engine/suggest/mask_suggestion.h"
#include "engine/suggest/region_report.h"

namespace studio {

// What the report of a suggestion needs from the document besides the rig.
struct MaskReportInputs {
  double min_influence = 0.05;           // Project::min_influence
  std::vector<std::string> marker_names; // the face markers; empty when not every one has a UV
  engine::Mesh::RowsX2f marker_uv;       // #marker_names by 2
};

struct MaskSuggestionResult {
  engine::Status status;
  std::uint64_t generation = 0; // the start() call this result answers
  engine::MaskSuggestionOptions options;
  engine::MaskSuggestion suggestion;
  std::vector<engine::RegionReport> reports; // one per suggested region
  Eigen::MatrixXf marker_weights;            // #markers by #K, m_k(q) of the suggested masks (0 rows: not placed)
  double seconds = 0.0;                      // wall time of the suggestion and its report
};

class MaskSuggestionJob {
public:
  // Starts suggesting masks. All inputs are copied.
  // @param[in] rig       the project's loaded rig
  // @param[in] sampling  engine::vertexMaskSampling of the rig's neutral (Document::sampling)
  // @param[in] options   K, sides, feather and the mask resolution (validated by engine::suggestMasks)
  // @param[in] report    the min influence and the face markers for the per-region report
  // @return the generation stored in the result, or 0 (nothing started) while a suggestion runs
  std::uint64_t start(const engine::Rig& rig, const engine::VertexMaskSampling& sampling,
                      const engine::MaskSuggestionOptions& options, const MaskReportInputs& report);
  bool running() const { return job_.running(); }
  // Fraction done in [0, 1]: 0.1 while suggesting (the engine reports no finer progress), 1 done.
  double progress() const { return job_.progress(); }
  // Blocks (on a condition variable) until the suggestion is done or `seconds` passed. @return true if none runs
  bool wait(double seconds = 1e9) { return job_.wait(seconds); }
  // Moves the finished result out, once. @return false if none is ready
  bool takeResult(MaskSuggestionResult& out) { return job_.takeResult(out); }

private:
  BackgroundJob<MaskSuggestionResult> job_;
  std::uint64_t generation_ = 0; // of the last start (UI thread only)
};

} // namespace studio
