#include "engine/solve/frame_resolve.h"

#include <cassert>

namespace engine {

std::string FrameResolve::setup(const Eigen::MatrixXd& S, const Eigen::MatrixXd& A, const solver::Settings& settings,
                                const solver::ShapeMask& solved) {
  S_ = S;
  settings_ = settings;
  ready_ = false;
  return setMarkerWeights(A, solved);
}

std::string FrameResolve::setMarkerWeights(const Eigen::MatrixXd& A, const solver::ShapeMask& solved) {
  auto next = std::make_unique<solver::BlendSolver>();
  if (std::string problem = next->setup(S_, A, settings_, solved); !problem.empty()) return problem;
  solver_ = std::move(next);
  ready_ = true;
  return {};
}

solver::SolveError FrameResolve::solve(const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present,
                                       const Eigen::VectorXd* previous, Eigen::MatrixXd& W) {
  assert(ready_ && "setup() first");
  solver::BlendSolver& solver = *solver_;
  assert(t.size() == 3 * solver.markerCount() && "one target per marker coordinate");
  const int shapes = solver.shapeCount(), regions = solver.regionCount();
  if (previous != nullptr && previous->size() == static_cast<Eigen::Index>(shapes) * regions) {
    for (int k = 0; k < regions; ++k)
      solver.setPrevious(k, previous->segment(static_cast<Eigen::Index>(k) * shapes, shapes));
  } else {
    solver.reset();
  }
  W.resize(shapes, regions);
  return solver.solveFrame(t, present, W, nullptr, true);
}

} // namespace engine
