#pragma once
// FrameResolve: re-solves ONE frame with new per-marker region weights, for live feedback while painting (the whole
// take is re-solved in the background after the stroke; this gives the current frame within the same UI frame).
// It is the same solve as retargetTake() for that frame (solver::BlendSolver with the project's basis and settings),
// warm-started from the take solve's previous frame, which is also the smoothing anchor.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "solver/blend_solver.h"

namespace engine {

class FrameResolve {
public:
  // Validates and precomputes for the basis and the marker weights.
  // @param[in] S         3*#markers by (#shapes+1) stabilized basis poses, neutral first (RetargetSetup::S)
  // @param[in] A         #markers by #regions m_k(q) (RetargetSetup::A, or the live painted weights)
  // @param[in] settings  the project's solver settings (RetargetSetup::settings)
  // @param[in] solved    #shapes by #regions: the shapes each region solves (RetargetSetup::solved, or recomputed
  //                      from the live masks); empty = every shape
  // @return "" or the solver's message
  std::string setup(const Eigen::MatrixXd& S, const Eigen::MatrixXd& A, const solver::Settings& settings,
                    const solver::ShapeMask& solved = {});
  // Replaces m_k(q) (same #markers; #regions may change, e.g. a region was added) and redoes the per-region
  // precomputation G_k = D^T A_k^2 D: about #regions * #shapes^2 * 3 #markers flops.
  // @return "" or the solver's message (then the previous weights stay in use)
  std::string setMarkerWeights(const Eigen::MatrixXd& A, const solver::ShapeMask& solved = {});

  // Solves one frame for every region.
  // @param[in]  t         3*#markers stabilized targets (mm)
  // @param[in]  present   #markers flags, or nullptr when all are present
  // @param[in]  previous  (#shapes*#regions) region-major weights of the previous frame (warm start and smoothing
  //                       anchor), or nullptr to start from the neutral
  // @param[out] W         #shapes by #regions: column k is region k's weights (resized)
  // @return SolveError::none, or non_finite_target
  solver::SolveError solve(const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present,
                           const Eigen::VectorXd* previous, Eigen::MatrixXd& W);

  bool ready() const { return ready_; }
  int markerCount() const { return solver_ ? solver_->markerCount() : 0; }
  int shapeCount() const { return solver_ ? solver_->shapeCount() : 0; }
  int regionCount() const { return solver_ ? solver_->regionCount() : 0; }
  const Eigen::MatrixXd& basis() const { return S_; }

private:
  Eigen::MatrixXd S_;
  solver::Settings settings_;
  std::unique_ptr<solver::BlendSolver> solver_; // replaced whole on new weights (never moved: it holds workspaces)
  bool ready_ = false;
};

} // namespace engine
