#include "solver/blend_solver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <thread>

namespace solver {
namespace {

constexpr int kChunkFrames = 256; // frames whose residuals solveFrames computes together (0.5 MB for 85 markers)

// Runs body(i) for i in [0, count) on up to `threads` threads, each taking a contiguous range.
template <class Body>
void parallelFor(int count, int threads, Body&& body) {
  threads = std::max(1, std::min(threads, count));
  if (threads == 1) {
    for (int i = 0; i < count; ++i)
      body(i);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  for (int t = 0; t < threads; ++t) {
    const int begin = count * t / threads, end = count * (t + 1) / threads;
    pool.emplace_back([begin, end, &body] {
      for (int i = begin; i < end; ++i)
        body(i);
    });
  }
  for (auto& th : pool)
    th.join();
}

int resolveThreads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

} // namespace

std::string BlendSolver::setup(const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& A,
                               const Settings& settings) {
  return setup(S, A, settings, ShapeMask());
}

std::string BlendSolver::setup(const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& A,
                               const Settings& settings, const ShapeMask& allowed) {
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
        return "basis entry (" + std::to_string(i) + ", " + std::to_string(j) +
               ") is not finite: " + std::to_string(S(i, j));
  for (int k = 0; k < A.cols(); ++k)
    for (int q = 0; q < markers; ++q)
      if (!std::isfinite(A(q, k)) || A(q, k) < 0.0)
        return "marker weight of marker " + std::to_string(q) + " in region " + std::to_string(k) +
               " must be finite and >= 0, got " + std::to_string(A(q, k));

  if (allowed.size() != 0 && (allowed.rows() != S.cols() - 1 || allowed.cols() != A.cols()))
    return "allowed shapes are " + std::to_string(allowed.rows()) + " by " + std::to_string(allowed.cols()) +
           ", expected #shapes (" + std::to_string(S.cols() - 1) + ") by #regions (" + std::to_string(A.cols()) + ")";

  settings_ = settings;
  marker_count_ = markers;
  shape_count_ = static_cast<int>(S.cols() - 1);
  region_count_ = static_cast<int>(A.cols());
  max_iterations_ = settings.max_iterations > 0 ? settings.max_iterations : 10 * (shape_count_ + 1) + 100;
  neutral_ = S.col(0);
  deltas_ = (S.rightCols(shape_count_).colwise() - S.col(0)).transpose();

  regions_.clear();
  regions_.resize(region_count_);
  for (int k = 0; k < region_count_; ++k) {
    RegionState& region = regions_[k];
    region.a2 = A.col(k).array().square();
    Eigen::VectorXd coordinate_weight(3 * markers);
    for (int q = 0; q < markers; ++q) {
      coordinate_weight.segment<3>(3 * q).setConstant(region.a2[q]);
      if (region.a2[q] != 0.0) region.weighted.push_back(q);
    }
    // (summed in marker order, as the frames' present weight is)
    region.weight_total = 0.0;
    for (const int q : region.weighted)
      region.weight_total += region.a2[q];
    const Eigen::MatrixXd G = deltas_ * coordinate_weight.asDiagonal() * deltas_.transpose();
    // G_ii = sum_q a_q^2 ||D_qi||^2 is exactly 0 when shape i moves none of the weighted markers. Absolute smoothing
    // keeps such a shape in the QP (its penalty holds it to the anchor); relative regularization scales with G_ii, so
    // it leaves it out like the unregularized solve does.
    const bool relative = settings.regularization == Regularization::relative;
    for (int i = 0; i < shape_count_; ++i)
      if ((allowed.size() == 0 || allowed(i, k) != 0) && ((!relative && settings.smoothing > 0.0) || G(i, i) != 0.0))
        region.shapes.push_back(i);
    const int s = static_cast<int>(region.shapes.size());
    region.deltas.resize(s, 3 * markers);
    region.G.resize(s, s);
    for (int a = 0; a < s; ++a) {
      region.deltas.row(a) = deltas_.row(region.shapes[a]);
      for (int b = 0; b < s; ++b)
        region.G(a, b) = G(region.shapes[a], region.shapes[b]);
    }
    // per shape: in the targets' units, or relative to the shape's own data term G_ii (then each weight shrinks by
    // 1/(1 + damping) and follows the data by 1/(1 + smoothing) per frame, however many markers it moves)
    region.damping.resize(s);
    region.smoothing.resize(s);
    for (int a = 0; a < s; ++a) {
      const double unit = relative ? region.G(a, a) : 1.0;
      region.damping[a] = settings.damping * unit;
      region.smoothing[a] = settings.smoothing * unit;
    }
    region.smooths = settings.smoothing > 0.0 && s > 0;
    region.G.diagonal() += region.damping + region.smoothing;
    const int w = static_cast<int>(region.weighted.size());
    region.E.resize(s, 3 * w);
    for (int j = 0; j < w; ++j) {
      const int q = region.weighted[j];
      region.E.middleCols<3>(3 * j) = region.a2[q] * region.deltas.middleCols<3>(3 * q);
    }
    region.rw.resize(3 * w);
    region.Q.resize(s, s);
    region.q_missing.assign(markers, 0);
    region.q_valid = false;
    region.c.resize(s);
    region.xs.resize(s);
    region.anchor.resize(s);
    region.qp.resize(s);
  }
  frame_.r.resize(3 * marker_count_);
  chunk_.clear();
  reset();
  return {};
}

void BlendSolver::reset() {
  for (auto& region : regions_) {
    region.x = Eigen::VectorXd::Zero(shape_count_);
    region.xs.setZero();
    region.ws = WorkingSet::coldStart(static_cast<int>(region.shapes.size()));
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
  // the shapes outside the region's QP are fixed at 0 (dropping them keeps sum x <= 1)
  const Eigen::VectorXd clamped = state.x;
  state.x.setZero();
  const int s = static_cast<int>(state.shapes.size());
  state.ws.bounds.assign(s, Bound::free);
  for (int a = 0; a < s; ++a) {
    const double value = clamped[state.shapes[a]];
    state.x[state.shapes[a]] = value;
    state.xs[a] = value;
    if (value == 0.0) state.ws.bounds[a] = Bound::lower;
    if (settings_.constraint == Constraint::box && value == 1.0) state.ws.bounds[a] = Bound::upper;
  }
  state.ws.sum_active = false; // the method adds it back when a step reaches it
}

bool BlendSolver::project(const double* t, const std::uint8_t* present, FrameProjection& out) const {
  out.present_count = marker_count_;
  for (int q = 0; q < marker_count_; ++q) {
    auto r = out.r.segment<3>(3 * q);
    if (present && !present[q]) {
      r.setZero();
      --out.present_count;
      continue;
    }
    r = Eigen::Map<const Eigen::Vector3d>(t + 3 * q) - neutral_.segment<3>(3 * q);
    if (!r.allFinite()) return false;
  }
  return true;
}

void BlendSolver::solveRegion(int k, const FrameProjection& frame, const std::uint8_t* present, bool warm,
                              double* w_out, SolveInfo* info) {
  RegionState& region = regions_[k];
  // Downdate G by the rank-3 terms of the missing markers instead of rebuilding it. Occlusions last many frames, so
  // the downdated Q is kept and redone only when the set of missing weighted markers changes.
  // (only the weighted markers matter; with every marker present, as in most frames, nothing needs checking)
  double weight_present = region.weight_total;
  bool any_missing = false, same_missing = region.q_valid;
  if (frame.present_count < marker_count_) {
    weight_present = 0.0;
    for (const int q : region.weighted) {
      const bool missing = !present[q];
      if (!missing) weight_present += region.a2[q];
      any_missing = any_missing || missing;
      same_missing = same_missing && (region.q_missing[q] != 0) == missing;
    }
  }
  const Eigen::MatrixXd* Q = &region.G;
  bool same_hessian = region.last_q == (any_missing ? 1 : 0);
  if (any_missing) {
    if (!same_missing) {
      same_hessian = false;
      region.Q = region.G;
      for (int q = 0; q < marker_count_; ++q) {
        const double a2 = region.a2[q];
        region.q_missing[q] = present && !present[q] && a2 != 0.0;
        if (!region.q_missing[q]) continue;
        for (int d = 0; d < 3; ++d)
          region.Q.noalias() -= a2 * region.deltas.col(3 * q + d) * region.deltas.col(3 * q + d).transpose();
      }
      region.q_valid = true;
    }
    Q = &region.Q;
  }

  // c = P_s a^2 + smoothing * x_prev; the constant term makes the reported objective the true one
  // (only the markers this region weighs: a soft mask covers a fraction of the face)
  const int s = static_cast<int>(region.shapes.size());
  const int* shapes = region.shapes.data();
  double constant = 0.0;
  const int weighted = static_cast<int>(region.weighted.size());
  for (int j = 0; j < weighted; ++j) {
    const int q = region.weighted[j];
    const auto r = frame.r.segment<3>(3 * q);
    region.rw.segment<3>(3 * j) = r;
    constant += region.a2[q] * r.squaredNorm();
  }
  region.c.noalias() = region.E * region.rw;
  if (region.smooths) {
    // (x is 0 on the shapes outside the QP, so xs is the anchor)
    region.anchor = region.xs;
    region.c += region.smoothing.cwiseProduct(region.anchor);
    constant += region.anchor.dot(region.smoothing.cwiseProduct(region.anchor));
  }
  Eigen::Map<Eigen::VectorXd> w(w_out, shape_count_);
  if (!warm) {
    region.xs.setZero();
    region.ws = WorkingSet::coldStart(s);
  }
  const QpResult result =
      region.qp.solve(*Q, region.c, settings_.constraint, region.xs, region.ws, max_iterations_, same_hessian);
  region.last_q = any_missing ? 1 : 0;
  const Eigen::VectorXd& g = region.qp.gradient();
  const Eigen::VectorXd& xs = region.xs;
  const double objective = xs.dot(g) - xs.dot(region.c) + constant;
  if (info) {
    double fit = objective - xs.dot(region.damping.cwiseProduct(xs));
    if (region.smooths) fit -= (xs - region.anchor).dot(region.smoothing.cwiseProduct(xs - region.anchor));
    info->error = SolveError::none;
    info->status = result.converged ? SolveStatus::converged : SolveStatus::iteration_limit;
    info->iterations = result.iterations;
    info->objective = objective;
    info->fit_rms = weight_present > 0.0 ? std::sqrt(std::max(fit, 0.0) / weight_present) : 0.0;
    info->marker_weight = weight_present;
    info->kkt_residual = result.kkt_residual;
    info->present_markers = frame.present_count;
  }
  // scatter: the shapes outside the QP stay at 0
  if (s == shape_count_) {
    region.x = xs;
  } else {
    for (int a = 0; a < s; ++a)
      region.x[shapes[a]] = xs[a];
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

SolveError
BlendSolver::solveFrames(const Eigen::Ref<const Eigen::MatrixXd>& T,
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
      f.r.resize(3 * marker_count_);
    }
  }
  std::vector<std::uint8_t> valid(std::min(frames, kChunkFrames));
  SolveError first_error = SolveError::none;
  for (int begin = 0; begin < frames; begin += kChunkFrames) {
    const int count = std::min(kChunkFrames, frames - begin);
    auto presence = [&](int f) { return present.size() ? present.col(f).data() : nullptr; };
    // project every frame of the chunk once; all regions share the projections
    parallelFor(count, threads,
                [&](int j) { valid[j] = project(T.col(begin + j).data(), presence(begin + j), chunk_[j]); });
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

} // namespace solver
