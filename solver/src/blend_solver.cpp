#include "solver/blend_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <thread>

namespace solver {
namespace {

constexpr int kChunkFrames = 256;  // frames projected together in solveFrames (~9 MB of P for 53 shapes, 85 markers)

// Runs body(i) for i in [0, count) on up to `threads` threads, each taking a contiguous range.
template <class Body>
void parallelFor(int count, int threads, Body&& body) {
  threads = std::max(1, std::min(threads, count));
  if (threads == 1) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (int t = 0; t < threads; ++t) {
    const int begin = count * t / threads, end = count * (t + 1) / threads;
    pool.emplace_back([begin, end, &body] {
      for (int i = begin; i < end; ++i) body(i);
    });
  }
  for (auto& th : pool) th.join();
}

int resolveThreads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

}  // namespace

std::string BlendSolver::setup(const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& A,
                               const Settings& settings) {
  // validate the inputs at the boundary, naming the index and the value
  const auto problems = validateSettings(settings);
  if (!problems.empty()) return "settings: " + problems.front();
  if (S.rows() < 3 || S.rows() % 3 != 0)
    return "basis has " + std::to_string(S.rows()) + " rows, expected 3 per marker (at least one marker)";
  if (S.cols() < 2)
    return "basis has " + std::to_string(S.cols()) + " columns, expected the neutral plus at least one shape";
  const int markers = static_cast<int>(S.rows() / 3);
  if (A.rows() != markers)
    return "marker weights have " + std::to_string(A.rows()) + " rows, the basis has " + std::to_string(markers) +
           " markers";
  if (A.cols() < 1) return "marker weights have no region columns";
  for (int j = 0; j < S.cols(); ++j)
    for (int i = 0; i < S.rows(); ++i)
      if (!std::isfinite(S(i, j)))
        return "basis entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite: " +
               std::to_string(S(i, j));
  for (int k = 0; k < A.cols(); ++k)
    for (int q = 0; q < markers; ++q)
      if (!std::isfinite(A(q, k)) || A(q, k) < 0.0)
        return "marker weight of marker " + std::to_string(q) + " in region " + std::to_string(k) +
               " must be finite and >= 0, got " + std::to_string(A(q, k));

  settings_ = settings;
  marker_count_ = markers;
  shape_count_ = static_cast<int>(S.cols() - 1);
  region_count_ = static_cast<int>(A.cols());
  max_iterations_ = settings.max_iterations > 0 ? settings.max_iterations : 10 * (shape_count_ + 1) + 100;
  neutral_ = S.col(0);
  deltas_ = (S.rightCols(shape_count_).colwise() - S.col(0)).transpose();

  const double regularisation = settings.damping + settings.smoothing;
  regions_.clear();
  regions_.resize(region_count_);
  for (int k = 0; k < region_count_; ++k) {
    RegionState& region = regions_[k];
    region.a2 = A.col(k).array().square();
    Eigen::VectorXd coordinate_weight(3 * markers);
    for (int q = 0; q < markers; ++q) coordinate_weight.segment<3>(3 * q).setConstant(region.a2[q]);
    region.G.noalias() = deltas_ * coordinate_weight.asDiagonal() * deltas_.transpose();
    region.G.diagonal().array() += regularisation;
    region.Q.resize(shape_count_, shape_count_);
    region.q_missing.assign(markers, 0);
    region.q_valid = false;
    region.c.resize(shape_count_);
    region.qp.resize(shape_count_);
  }
  frame_.P.resize(shape_count_, marker_count_);
  frame_.rr.resize(marker_count_);
  chunk_.clear();
  reset();
  return {};
}

void BlendSolver::reset() {
  for (auto& region : regions_) {
    region.x = Eigen::VectorXd::Zero(shape_count_);
    region.ws = WorkingSet::coldStart(shape_count_);
  }
}

void BlendSolver::setPrevious(int region, const Eigen::Ref<const Eigen::VectorXd>& x) {
  assert(region >= 0 && region < region_count_ && "region index out of range");
  assert(x.size() == shape_count_ && "x must have #shapes entries");
  RegionState& state = regions_[region];
  // clamp into the feasible set, then read the working set off the bounds that hold
  state.x = x.cwiseMax(0.0);
  if (settings_.constraint == Constraint::box) state.x = state.x.cwiseMin(1.0);
  const double sum = state.x.sum();
  if (settings_.constraint == Constraint::simplex && sum > 1.0) state.x /= sum;
  state.ws.bounds.assign(shape_count_, Bound::free);
  for (int i = 0; i < shape_count_; ++i) {
    if (state.x[i] == 0.0) state.ws.bounds[i] = Bound::lower;
    if (settings_.constraint == Constraint::box && state.x[i] == 1.0) state.ws.bounds[i] = Bound::upper;
  }
  state.ws.sum_active = false;  // the method adds it back when a step reaches it
}

bool BlendSolver::project(const double* t, const std::uint8_t* present, FrameProjection& out) const {
  for (int q = 0; q < marker_count_; ++q) {
    if (present && !present[q]) {
      out.P.col(q).setZero();
      out.rr[q] = 0.0;
      continue;
    }
    const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(t + 3 * q) - neutral_.segment<3>(3 * q);
    if (!r.allFinite()) return false;
    out.P.col(q).noalias() = deltas_.middleCols<3>(3 * q) * r;
    out.rr[q] = r.squaredNorm();
  }
  return true;
}

void BlendSolver::solveRegion(int k, const FrameProjection& frame, const std::uint8_t* present, bool warm,
                              double* w_out, SolveInfo* info) {
  RegionState& region = regions_[k];
  // Downdate G by the rank-3 terms of the missing markers instead of rebuilding it. Occlusions last many frames, so
  // the downdated Q is kept and redone only when the set of missing weighted markers changes.
  double weight_present = 0.0;
  bool any_missing = false, same_missing = region.q_valid;
  for (int q = 0; q < marker_count_; ++q) {
    const double a2 = region.a2[q];
    const bool missing = present && !present[q];
    if (!missing) weight_present += a2;
    const bool drops = missing && a2 != 0.0;
    any_missing = any_missing || drops;
    same_missing = same_missing && (region.q_missing[q] != 0) == drops;
  }
  const Eigen::MatrixXd* Q = &region.G;
  if (any_missing) {
    if (!same_missing) {
      region.Q = region.G;
      for (int q = 0; q < marker_count_; ++q) {
        const double a2 = region.a2[q];
        region.q_missing[q] = present && !present[q] && a2 != 0.0;
        if (!region.q_missing[q]) continue;
        for (int d = 0; d < 3; ++d)
          region.Q.noalias() -= a2 * deltas_.col(3 * q + d) * deltas_.col(3 * q + d).transpose();
      }
      region.q_valid = true;
    }
    Q = &region.Q;
  }

  // c = P a^2 + smoothing * x_prev; the constant term makes the reported objective the true one
  // (only the markers this region weighs: a soft mask covers a fraction of the face)
  region.c.setZero();
  double constant = 0.0;
  for (int q = 0; q < marker_count_; ++q) {
    const double a2 = region.a2[q];
    if (a2 == 0.0) continue;
    region.c.noalias() += a2 * frame.P.col(q);
    constant += a2 * frame.rr[q];
  }
  const double anchor_norm2 = region.x.squaredNorm();
  if (settings_.smoothing > 0.0) {
    region.c += settings_.smoothing * region.x;
    constant += settings_.smoothing * anchor_norm2;
  }
  // smoothing needs the anchor after the solve; keep it in the caller's output slot until then
  Eigen::Map<Eigen::VectorXd> w(w_out, shape_count_);
  w = region.x;
  if (!warm) {
    region.x.setZero();
    region.ws = WorkingSet::coldStart(shape_count_);
  }
  const QpResult result = region.qp.solve(*Q, region.c, settings_.constraint, region.x, region.ws, max_iterations_);
  const Eigen::VectorXd& g = region.qp.gradient();
  const double objective = region.x.dot(g) - region.x.dot(region.c) + constant;
  if (info) {
    double fit = objective - settings_.damping * region.x.squaredNorm();
    if (settings_.smoothing > 0.0) fit -= settings_.smoothing * (region.x - w).squaredNorm();
    info->error = SolveError::none;
    info->status = result.converged ? SolveStatus::converged : SolveStatus::iteration_limit;
    info->iterations = result.iterations;
    info->objective = objective;
    info->fit_rms = weight_present > 0.0 ? std::sqrt(std::max(fit, 0.0) / weight_present) : 0.0;
    info->kkt_residual = result.kkt_residual;
    int count = marker_count_;
    if (present) count = static_cast<int>(std::count_if(present, present + marker_count_, [](auto p) { return p; }));
    info->present_markers = count;
  }
  w = region.x;
}

SolveError BlendSolver::solveFrame(const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present,
                                   Eigen::Ref<Eigen::MatrixXd> W, SolveInfo* info, bool warm) {
  assert(t.size() == 3 * marker_count_ && "t must have 3 entries per marker");
  assert(W.rows() == shape_count_ && W.cols() == region_count_ && "W must be #shapes by #regions");
  if (!project(t.data(), present, frame_)) return SolveError::non_finite_target;
  for (int k = 0; k < region_count_; ++k)
    solveRegion(k, frame_, present, warm, W.col(k).data(), info ? info + k : nullptr);
  return SolveError::none;
}

SolveError BlendSolver::solveFrames(
    const Eigen::Ref<const Eigen::MatrixXd>& T,
    const Eigen::Ref<const Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>>& present,
    Eigen::Ref<Eigen::MatrixXd> W, SolveInfo* info, int threads) {
  assert(T.rows() == 3 * marker_count_ && "T must have 3 rows per marker");
  assert((present.size() == 0 || (present.rows() == marker_count_ && present.cols() == T.cols())) &&
         "present must be #markers by #frames or empty");
  assert(W.rows() == shape_count_ * region_count_ && W.cols() == T.cols() && "W must be (#shapes*#regions) by #frames");
  threads = resolveThreads(threads);
  const int frames = static_cast<int>(T.cols());
  if (static_cast<int>(chunk_.size()) < std::min(frames, kChunkFrames)) {
    chunk_.resize(std::min(frames, kChunkFrames));
    for (auto& f : chunk_) {
      f.P.resize(shape_count_, marker_count_);
      f.rr.resize(marker_count_);
    }
  }
  std::vector<std::uint8_t> valid(std::min(frames, kChunkFrames));
  SolveError first_error = SolveError::none;
  for (int begin = 0; begin < frames; begin += kChunkFrames) {
    const int count = std::min(kChunkFrames, frames - begin);
    auto presence = [&](int f) { return present.size() ? present.col(f).data() : nullptr; };
    // project every frame of the chunk once; all regions share the projections
    parallelFor(count, threads, [&](int j) { valid[j] = project(T.col(begin + j).data(), presence(begin + j), chunk_[j]); });
    // each region walks the chunk in order (warm start and smoothing chain frame to frame)
    parallelFor(region_count_, threads, [&](int k) {
      for (int j = 0; j < count; ++j) {
        const int f = begin + j;
        double* w = W.col(f).data() + k * shape_count_;
        SolveInfo* slot = info ? info + static_cast<size_t>(f) * region_count_ + k : nullptr;
        if (!valid[j]) {
          Eigen::Map<Eigen::VectorXd>(w, shape_count_) = regions_[k].x;
          if (slot) *slot = SolveInfo{SolveError::non_finite_target, SolveStatus::not_run};
          continue;
        }
        solveRegion(k, chunk_[j], presence(f), true, w, slot);
      }
    });
    for (int j = 0; j < count && first_error == SolveError::none; ++j)
      if (!valid[j]) first_error = SolveError::non_finite_target;
  }
  return first_error;
}

}  // namespace solver
