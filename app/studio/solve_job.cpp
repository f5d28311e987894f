#include "solve_job.h"

#include <chrono>

#include "engine/io/take_io.h"
#include "engine/solve/retarget_warnings.h"
#include "ui_wake.h"

namespace studio {

SolveJob::~SolveJob() {
  cancel();
}

void SolveJob::start(const engine::Project& project, int take_index, const Eigen::MatrixXf& marker_weights,
                     const std::vector<std::string>& region_names, const solver::ShapeMask& solved,
                     std::uint64_t mask_revision, bool reuse_setup) {
  cancel();
  cancel_ = false;
  progress_ = 0.0;
  running_ = true;
  ++started_;
  worker_ = std::thread(&SolveJob::run, this, project, take_index, marker_weights, region_names, solved, mask_revision,
                        reuse_setup);
}

void SolveJob::cancel() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
  running_ = false;
}

bool SolveJob::takeResult(SolveResult& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!result_) return false;
  out = std::move(*result_);
  result_.reset();
  if (worker_.joinable() && !running_) worker_.join();
  return true;
}

bool SolveJob::wait(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (running_ && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return !running_;
}

void SolveJob::run(engine::Project project, int take_index, Eigen::MatrixXf marker_weights,
                   std::vector<std::string> region_names, solver::ShapeMask solved, std::uint64_t mask_revision,
                   bool reuse_setup) {
  const auto started = std::chrono::steady_clock::now();
  SolveResult result;
  result.mask_revision = mask_revision;
  auto finish = [&] {
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!cancel_) result_ = std::move(result);
    running_ = false;
    wakeUi(); // the loop may sleep in glfwWaitEvents
  };
  if (take_index < 0 || take_index >= static_cast<int>(project.takes.size())) {
    result.status =
        engine::Status::failure(project.file.string(), "the project has no take " + std::to_string(take_index) +
                                                           " (it has " + std::to_string(project.takes.size()) + ")");
    return finish();
  }
  result.take_file = project.takes[take_index];
  result.shapes_without_pose = project.shapesWithoutPose();
  if (!result.shapes_without_pose.empty()) {
    // Not solvable yet: read the take for the timeline and its head fit (the stabilizer needs the neutral only).
    setup_.reset();
    targets_.reset();
    const size_t missing = result.shapes_without_pose.size();
    result.status = engine::Status::failure(
        project.file.string(), "no solve until every shape has a basis pose: " + std::to_string(missing) + " of " +
                                   std::to_string(project.rig.shapes.size()) + " have none (the Basis panel)");
    engine::Status read;
    const engine::Take* take = cache_.get(result.take_file, read);
    if (take == nullptr) {
      result.status = read;
      return finish();
    }
    result.rate = take->rate;
    result.frame_count = take->frameCount();
    engine::RetargetSetup neutral;
    neutral.face_markers = project.face_markers;
    neutral.head_markers = project.head_markers;
    Eigen::MatrixXd S;
    if (!project.head_markers.empty() && engine::buildBasis(project, cache_, true, S, neutral.stabilizer) &&
        !engine::takeHeadFit(neutral, *take, result.take_file.string(), result.head_rms))
      result.head_rms.clear();
    progress_ = 1.0;
    return finish();
  }
  // The basis and stabilizer depend only on the project; reuse them when only the masks changed.
  if (!reuse_setup || !setup_) {
    auto basis = std::make_unique<engine::RetargetSetup>();
    result.status = engine::prepareBasisSetup(project, overrides_, cache_, *basis);
    targets_.reset();
    if (!result.status) {
      setup_.reset();
      return finish();
    }
    setup_ = std::move(basis);
  }
  // The regions: the live masks' m_k(q), with the regions added or removed since the save and the shapes each region
  // solves by the influence of the masks as painted; or the global solve's one region. Without live weights (markers
  // without UVs) the project's own set-up gives its error.
  engine::RetargetSetup setup = *setup_;
  const std::string file = project.file.string();
  const bool live = marker_weights.rows() == setup.markerCount() &&
                    marker_weights.cols() == static_cast<Eigen::Index>(region_names.size());
  const bool solved_fits =
      solved.rows() == setup.shapeCount() && solved.cols() == static_cast<Eigen::Index>(region_names.size());
  if (setup.mode == engine::SolveMode::global)
    result.status = engine::setGlobalRegion(setup, file);
  else if (live)
    result.status = engine::setRegions(setup, marker_weights.cast<double>(), region_names,
                                       solved_fits ? solved : solver::ShapeMask(), {}, file);
  else
    result.status = engine::prepareRetarget(project, overrides_, cache_, setup);
  if (!result.status) return finish();

  const engine::Take* take = cache_.get(result.take_file, result.status);
  if (take == nullptr) return finish();
  result.rate = take->rate;
  result.frame_count = take->frameCount();
  result.region_count = setup.regionCount();
  result.shape_count = setup.shapeCount();
  result.weights.setZero(static_cast<Eigen::Index>(setup.regionCount()) * setup.shapeCount(), take->frameCount());
  const engine::WeightSink sink = [&](int first, const Eigen::MatrixXd& W) -> std::string {
    if (cancel_) return "cancelled";
    result.weights.middleCols(first, W.cols()) = W.cast<float>();
    return {};
  };
  const engine::Progress progress = [this](double fraction) { progress_ = fraction; };
  result.status = engine::retargetTake(setup, *take, result.take_file.string(), sink, &result.summary, progress);
  // The stabilized targets depend on the setup and the take only: computed once, shared by later results.
  if (result.status && !cancel_ && (!targets_ || targets_file_ != result.take_file)) {
    auto targets = std::make_shared<engine::FrameTargets>();
    if (engine::frameTargets(setup, *take, result.take_file.string(), *targets)) {
      targets_ = std::move(targets);
      targets_file_ = result.take_file;
    }
  }
  if (result.status) {
    result.head_rms = result.summary.head_rms;
    result.setup = std::make_shared<engine::RetargetSetup>(setup);
    result.targets = targets_;
  }
  progress_ = 1.0;
  finish();
}

} // namespace studio
