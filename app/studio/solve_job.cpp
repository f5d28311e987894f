#include "solve_job.h"

#include <chrono>
#include <utility>

#include "engine/io/take_io.h"
#include "engine/solve/retarget_warnings.h"

namespace studio {
namespace {

using Context = BackgroundJob<SolveResult, SolveJobState>::Context;

constexpr double kStabilizedProgress = 0.1; // progress once the take is stabilized; the solve takes the rest

// What one run solves (copied from the UI thread at start()).
struct SolveRequest {
  engine::Project project;
  int take_index = 0;
  Eigen::MatrixXf marker_weights;
  std::vector<std::string> region_names;
  solver::ShapeMask solved;
  bool reuse_setup = false;
  engine::RetargetOverrides overrides;
};

// A take that cannot be solved yet (shapes without a basis pose): read it for the timeline and its head fit (the
// stabilizer needs the neutral only).
void readUnposedTake(const engine::Project& project, SolveJobState& state, SolveResult& result) {
  state.basis.reset();
  state.targets.reset();
  const size_t missing = result.shapes_without_pose.size();
  result.status = engine::Status::failure(
      project.file.string(), "no solve until every shape has a basis pose: " + std::to_string(missing) + " of " +
                                 std::to_string(project.rig.shapes.size()) + " have none (the Basis panel)");
  engine::Status read;
  const engine::Take* take = state.cache.get(result.take_file, read);
  if (take == nullptr) {
    result.status = read;
    return;
  }
  result.rate = take->rate;
  result.frame_count = take->frameCount();
  engine::RetargetSetup neutral;
  neutral.face_markers = project.face_markers;
  neutral.head_markers = project.head_markers;
  Eigen::MatrixXd S;
  if (!project.head_markers.empty() && engine::buildBasis(project, state.cache, true, S, neutral.stabilizer) &&
      !engine::takeHeadFit(neutral, *take, result.take_file.string(), result.head_rms))
    result.head_rms.clear();
}

// The solve set-up: the basis (kept from the last run when only the masks changed), then the regions: the live
// masks' m_k(q), with the regions added or removed since the save and the shapes each region solves by the influence
// of the masks as painted; or the global solve's one region. Without live weights (markers without UVs) the
// project's own set-up gives its error.
engine::Status solveSetup(const SolveRequest& request, SolveJobState& state, engine::RetargetSetup& setup) {
  const engine::Project& project = request.project;
  if (!request.reuse_setup || !state.basis) {
    auto basis = std::make_unique<engine::RetargetSetup>();
    const engine::Status status = engine::prepareBasisSetup(project, request.overrides, state.cache, *basis);
    state.basis.reset();
    state.targets.reset(); // stabilized with the old basis's stabilizer
    if (!status) return status;
    state.basis = std::move(basis);
  }
  setup = *state.basis;
  const std::string file = project.file.string();
  const Eigen::Index regions = static_cast<Eigen::Index>(request.region_names.size());
  const bool live = request.marker_weights.rows() == setup.markerCount() && request.marker_weights.cols() == regions;
  const bool solved_fits = request.solved.rows() == setup.shapeCount() && request.solved.cols() == regions;
  if (setup.mode == engine::SolveMode::global) return engine::setGlobalRegion(setup, file);
  if (live)
    return engine::setRegions(setup, request.marker_weights.cast<double>(), request.region_names,
                              solved_fits ? request.solved : solver::ShapeMask(), {}, file);
  return engine::prepareRetarget(project, request.overrides, state.cache, setup);
}

void solveTake(const SolveRequest& request, Context& context, SolveResult& result) {
  const engine::Project& project = request.project;
  SolveJobState& state = context.state();
  if (request.take_index < 0 || request.take_index >= static_cast<int>(project.takes.size())) {
    result.status =
        engine::Status::failure(project.file.string(), "the project has no take " + std::to_string(request.take_index) +
                                                           " (it has " + std::to_string(project.takes.size()) + ")");
    return;
  }
  result.take_file = project.takes[request.take_index];
  result.shapes_without_pose = project.shapesWithoutPose();
  if (!result.shapes_without_pose.empty()) return readUnposedTake(project, state, result);
  engine::RetargetSetup setup;
  result.status = solveSetup(request, state, setup);
  if (!result.status) return;

  const engine::Take* take = state.cache.get(result.take_file, result.status);
  if (take == nullptr) return;
  result.rate = take->rate;
  result.frame_count = take->frameCount();
  result.region_count = setup.regionCount();
  result.shape_count = setup.shapeCount();
  const std::string take_file = result.take_file.string();
  // Every frame stabilized once: the targets depend on the basis's stabilizer and the take only, so they are kept
  // for the next solve of this take and shared with the results.
  if (!state.targets || state.targets_file != result.take_file) {
    state.targets.reset();
    auto targets = std::make_shared<engine::FrameTargets>();
    result.status = engine::frameTargets(
        setup, *take, take_file, *targets, [&](double f) { context.setProgress(kStabilizedProgress * f); },
        [&] { return context.cancelled(); });
    if (!result.status) return;
    state.targets = std::move(targets);
    state.targets_file = result.take_file;
  }
  context.setProgress(kStabilizedProgress);
  result.weights.setZero(static_cast<Eigen::Index>(setup.regionCount()) * setup.shapeCount(), take->frameCount());
  const engine::WeightSink sink = [&](int first, const Eigen::MatrixXd& W) {
    if (context.cancelled()) return engine::Status::failure(take_file, "cancelled");
    result.weights.middleCols(first, W.cols()) = W.cast<float>();
    return engine::Status::success();
  };
  const engine::Progress progress = [&](double f) {
    context.setProgress(kStabilizedProgress + (1.0 - kStabilizedProgress) * f);
  };
  result.status = engine::retargetTargets(setup, *state.targets, take_file, sink, &result.summary, progress);
  if (!result.status) return;
  result.head_rms = result.summary.head_rms;
  result.setup = std::make_shared<engine::RetargetSetup>(std::move(setup));
  result.targets = state.targets;
}

} // namespace

void SolveJob::start(const engine::Project& project, int take_index, const Eigen::MatrixXf& marker_weights,
                     const std::vector<std::string>& region_names, const solver::ShapeMask& solved,
                     std::uint64_t mask_revision, bool reuse_setup) {
  ++started_;
  SolveRequest request{project, take_index, marker_weights, region_names, solved, reuse_setup, overrides_};
  job_.restart([request = std::move(request), mask_revision](Context& context) {
    const auto begin = std::chrono::steady_clock::now();
    SolveResult result;
    result.mask_revision = mask_revision;
    solveTake(request, context, result);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return result;
  });
}

} // namespace studio
