#include "engine/solve/take_weights.h"

namespace engine {

Status solveTakeWeights(const RetargetSetup& setup, const Project& project, const Take& take,
                        const std::string& take_file, TakeWeights& out, const Progress& progress, int threads) {
  TakeWeights result;
  result.project_file = project.file.string();
  result.take_file = take_file;
  result.rate = take.rate;
  result.first_frame = take.first_frame;
  result.mode = setup.mode;
  result.settings = setup.settings;
  result.region_names = setup.region_names;
  result.shape_names = setup.shape_names;
  result.solved = setup.solved;
  result.W.resize(static_cast<Eigen::Index>(setup.regionCount()) * setup.shapeCount(), take.frameCount());
  const Status status = retargetTake(
      setup, take, take_file,
      [&](int first, const Eigen::MatrixXd& W) {
        result.W.middleCols(first, W.cols()) = W;
        return std::string();
      },
      &result.summary, progress, threads);
  if (!status) return status;
  out = std::move(result);
  return Status::success();
}

} // namespace engine
