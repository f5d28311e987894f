// solver_bench: BlendSolver against ALGLIB's dense QP (minqp) and dlib's solve_qp_using_smo on one synthetic take.
//
//   solver_bench --summary-json [--peer-stride N] [--alglib dense_ipm|bleic|dense_aul] [--alglib-eps E]
//       prints one JSON line (medians per region-frame) on stdout, details on stderr, and exits 0
//   solver_bench [the same options] [Google Benchmark flags]
//       the detailed Google Benchmark table (means per region-frame)
//
// Every figure comes from the same problem (bench/solver_bench_problem.h): 53 shapes, 85 markers, 8 soft regions,
// 7,200 frames, the simplex constraint, default settings (no damping, no smoothing). Our solver runs on every frame;
// the peers run on every N-th frame (default 10) because they are slow. They are warm-started from the exact optimum
// of the frame before (as if they had solved it), get the same per-region quadratic terms precomputed outside the
// timed region, and pay, like ours, for one shared projection of the targets per frame plus, per region, the linear
// term and the solve. They must reach the full least-squares objective within 1e-9 relative: ALGLIB DENSE-IPM with
// eps = 1e-12 (the fastest minqp algorithm that does on this take), dlib with its duality-gap eps set from the
// previous frame's objective. Everything is single-threaded.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include "alglib_qp_peer.h"
#include "dlib_qp_peer.h"
#include "solver/blend_solver.h"
#include "solver_bench_problem.h"

namespace {

using Clock = std::chrono::steady_clock;

// What the peers must reach: the full least-squares objective within this relative distance of the optimum.
constexpr double kRelativeObjectiveTolerance = 1e-9;
constexpr unsigned long kDlibMaxIterations = 1000000;
constexpr double kTiny = 1e-300;

double seconds(Clock::time_point begin, Clock::time_point end) {
  return std::chrono::duration<double>(end - begin).count();
}

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Per-frame times in microseconds per region: the steady clock (what every figure uses) and this thread's CPU time
// (a cross-check: on a loaded machine, preemption inflates the first but not the second).
struct FrameTimes {
  std::vector<double> wall, cpu;
  template <class Body>
  void time(int regions, Body&& body) {
    const double cpu_begin = threadCpuSeconds();
    const auto begin = Clock::now();
    body();
    const auto end = Clock::now();
    cpu.push_back(1e6 * (threadCpuSeconds() - cpu_begin) / regions);
    wall.push_back(1e6 * seconds(begin, end) / regions);
  }
};

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  double m = values[mid];
  if (values.size() % 2 == 0) m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + mid));
  return m;
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values)
    sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// [SECTION] Scenario: the problem, our reference solution and the peers' precomputed data

struct Scenario {
  bench::SolverBenchProblem problem;
  int nb = 0, nm = 0, regions = 0, frames = 0;
  Eigen::MatrixXd Dt;                  // #shapes by 3*#markers: (S_i - S_0)^T, marker q's 3 columns contiguous
  Eigen::MatrixXd St;                  // (#shapes+1) by 3*#markers: S^T
  Eigen::MatrixXd a2;                  // #markers by #regions squared region weights
  Eigen::MatrixXd reference;           // (#shapes*#regions) by #frames: BlendSolver::solveFrames, warm, 1 thread
  Eigen::MatrixXd reference_objective; // #regions by #frames: SolveInfo::objective of the reference
  int reference_not_converged = 0;

  // The full least-squares objective of region k at frame f: sum_q a_kq^2 ||(S_0 + D x - t)_q||^2 over present q,
  // evaluated on the residuals (not from Q and c) so that it is independent of every solver's bookkeeping.
  double objective(int k, int f, const Eigen::Ref<const Eigen::VectorXd>& x) const {
    const auto& S = problem.S;
    double sum = 0.0;
    for (int q = 0; q < nm; ++q) {
      if (!problem.present(q, f) || a2(q, k) == 0.0) continue;
      const Eigen::Vector3d neutral = S.col(0).segment<3>(3 * q);
      const Eigen::Vector3d fit = neutral + (S.block(3 * q, 1, 3, nb).colwise() - neutral) * x;
      sum += a2(q, k) * (fit - problem.T.block<3, 1>(3 * q, f)).squaredNorm();
    }
    return sum;
  }
  // Region k's quadratic terms for the presence pattern of frame f: delta form D^T W D and full form S^T W S.
  void quadratics(int k, int f, Eigen::MatrixXd& Q, Eigen::MatrixXd& Q_full) const {
    Eigen::VectorXd w(3 * nm);
    for (int q = 0; q < nm; ++q)
      w.segment<3>(3 * q).setConstant(problem.present(q, f) ? a2(q, k) : 0.0);
    Q.noalias() = Dt * w.asDiagonal() * Dt.transpose();
    Q_full.noalias() = St * w.asDiagonal() * St.transpose();
  }
  // True when regions k's quadratic term differs between frames f and g (a weighted marker changed presence).
  bool quadraticChanged(int k, int f, int g) const {
    for (int q = 0; q < nm; ++q)
      if (a2(q, k) != 0.0 && problem.present(q, f) != problem.present(q, g)) return true;
    return false;
  }
};

const Scenario& scenario() {
  static const Scenario s = [] {
    Scenario out;
    out.problem = bench::solverBenchProblem();
    const auto& p = out.problem;
    out.nb = static_cast<int>(p.S.cols() - 1);
    out.nm = static_cast<int>(p.A.rows());
    out.regions = static_cast<int>(p.A.cols());
    out.frames = static_cast<int>(p.T.cols());
    out.St = p.S.transpose();
    out.Dt = (p.S.rightCols(out.nb).colwise() - p.S.col(0)).transpose();
    out.a2 = p.A.array().square();
    solver::BlendSolver solver;
    if (const std::string error = solver.setup(p.S, p.A, {}); !error.empty()) {
      std::fprintf(stderr, "solver_bench: setup failed: %s\n", error.c_str());
      std::exit(1);
    }
    out.reference.resize(out.nb * out.regions, out.frames);
    std::vector<solver::SolveInfo> info(static_cast<size_t>(out.frames) * out.regions);
    solver.solveFrames(p.T, p.present, out.reference, info.data(), 1);
    out.reference_objective.resize(out.regions, out.frames);
    for (int f = 0; f < out.frames; ++f)
      for (int k = 0; k < out.regions; ++k) {
        const auto& i = info[static_cast<size_t>(f) * out.regions + k];
        out.reference_objective(k, f) = i.objective;
        out.reference_not_converged += i.status != solver::SolveStatus::converged;
      }
    return out;
  }();
  return s;
}

// [SECTION] Peers: one frame = the shared projection of the targets plus one solve per region

// ALGLIB minqp on the delta form (the same x, Q and c as BlendSolver).
class AlglibFrames {
public:
  AlglibFrames(const Scenario& s, bench::AlglibAlgorithm algorithm, double eps) : s_(s), peers_(s.regions) {
    for (auto& peer : peers_)
      peer.setup(s.nb, solver::Constraint::simplex, algorithm, eps);
    P_.resize(s.nb, s.nm);
    c_.resize(s.nb);
    X_.resize(s.nb, s.regions);
    last_.assign(s.regions, -1);
  }
  // Untimed: hands each region the quadratic term of frame f's presence pattern when it changed.
  void prepare(int f) {
    for (int k = 0; k < s_.regions; ++k) {
      if (last_[k] >= 0 && !s_.quadraticChanged(k, f, last_[k])) continue;
      s_.quadratics(k, f, Q_, Q_full_);
      peers_[k].setQuadratic(Q_);
      last_[k] = f;
    }
  }
  // Timed: the linear terms and the solves, warm-started from the reference optimum of frame f - 1.
  int solve(int f) {
    int failures = 0;
    for (int q = 0; q < s_.nm; ++q) {
      if (!s_.problem.present(q, f)) {
        P_.col(q).setZero();
        continue;
      }
      const Eigen::Vector3d r = s_.problem.T.block<3, 1>(3 * q, f) - s_.problem.S.block<3, 1>(3 * q, 0);
      P_.col(q).noalias() = s_.Dt.middleCols<3>(3 * q) * r;
    }
    for (int k = 0; k < s_.regions; ++k) {
      c_.noalias() = P_ * s_.a2.col(k);
      const int termination = peers_[k].solve(c_, s_.reference.col(f - 1).segment(k * s_.nb, s_.nb), X_.col(k));
      failures += termination <= 0;
    }
    return failures;
  }
  const Eigen::MatrixXd& solution() const { return X_; }

private:
  const Scenario& s_;
  std::vector<bench::AlglibQpPeer> peers_;
  std::vector<int> last_; // frame whose presence pattern each region's quadratic term has
  Eigen::MatrixXd P_, Q_, Q_full_, X_;
  Eigen::VectorXd c_;
};

// dlib SMO on the full-weight form: Q = S^T A^2 S, b = S^T A^2 t over the #shapes+1 weights, sum(w) = 1.
class DlibFrames {
public:
  explicit DlibFrames(const Scenario& s) : s_(s), peers_(s.regions) {
    P_.resize(s.nb + 1, s.nm);
    b_.resize(s.nb + 1);
    w_.resize(s.nb + 1);
    X_.resize(s.nb, s.regions);
    last_.assign(s.regions, -1);
  }
  void prepare(int f) {
    for (int k = 0; k < s_.regions; ++k) {
      if (last_[k] >= 0 && !s_.quadraticChanged(k, f, last_[k])) continue;
      s_.quadratics(k, f, Q_, Q_full_);
      peers_[k].setQuadratic(Q_full_);
      last_[k] = f;
    }
  }
  // Timed. dlib stops on its duality gap, which bounds (half) the distance of the least-squares objective to the
  // optimum: eps = tolerance * objective / 2 reaches the same relative tolerance as we ask of ALGLIB. The objective
  // scale is the previous frame's optimum, which a tracker knows.
  int solve(int f) {
    int capped = 0;
    iterations_ = 0;
    for (int q = 0; q < s_.nm; ++q) {
      if (!s_.problem.present(q, f)) {
        P_.col(q).setZero();
        continue;
      }
      P_.col(q).noalias() = s_.St.middleCols<3>(3 * q) * s_.problem.T.block<3, 1>(3 * q, f);
    }
    for (int k = 0; k < s_.regions; ++k) {
      b_.noalias() = P_ * s_.a2.col(k);
      const auto start = s_.reference.col(f - 1).segment(k * s_.nb, s_.nb);
      w_.tail(s_.nb) = start;
      w_[0] = std::max(0.0, 1.0 - start.sum());
      const double eps = 0.5 * kRelativeObjectiveTolerance * std::max(s_.reference_objective(k, f - 1), kTiny);
      const unsigned long iterations = peers_[k].solve(b_, w_, eps, kDlibMaxIterations);
      capped += iterations >= kDlibMaxIterations;
      iterations_ += static_cast<double>(iterations);
      X_.col(k) = w_.tail(s_.nb);
    }
    return capped;
  }
  const Eigen::MatrixXd& solution() const { return X_; }
  double iterations() const { return iterations_; }

private:
  const Scenario& s_;
  std::vector<bench::DlibQpPeer> peers_;
  std::vector<int> last_;
  Eigen::MatrixXd P_, Q_, Q_full_, X_;
  Eigen::VectorXd b_, w_;
  double iterations_ = 0.0;
};

struct Options {
  bool summary_json = false;
  int peer_stride = 10;
  bench::AlglibAlgorithm alglib = bench::AlglibAlgorithm::dense_ipm;
  double alglib_eps = 0.0; // 0 = the algorithm's default below
};
Options g_options;

// ALGLIB's stopping tolerance: the loosest setting that still meets kRelativeObjectiveTolerance on this take.
double alglibEps() {
  if (g_options.alglib_eps > 0.0) return g_options.alglib_eps;
  switch (g_options.alglib) {
  case bench::AlglibAlgorithm::dense_ipm:
    return 1e-12;
  case bench::AlglibAlgorithm::bleic:
    return 1e-9;
  case bench::AlglibAlgorithm::dense_aul:
    return 1e-9;
  }
  return 1e-12;
}

std::vector<int> peerFrames(const Scenario& s, int stride) {
  std::vector<int> frames;
  for (int f = stride; f < s.frames; f += stride)
    frames.push_back(f);
  return frames;
}

// [SECTION] Summary: one JSON line of medians

int runSummary() {
  const auto wall_begin = Clock::now();
  const Scenario& s = scenario();
  const auto& p = s.problem;
  const int K = s.regions;
  const double region_frames = static_cast<double>(s.frames) * K;

  // ours, warm: solveFrame on every frame in order, one steady-clock reading per frame
  solver::BlendSolver warm;
  warm.setup(p.S, p.A, {});
  Eigen::MatrixXd W(s.nb, K);
  std::vector<solver::SolveInfo> info(K);
  FrameTimes warm_times, cold_times;
  double warm_iterations = 0.0, cold_iterations = 0.0, max_batch_difference = 0.0, max_cold_gap = 0.0;
  int not_converged = 0;
  for (int f = 0; f < s.frames; ++f) {
    warm_times.time(K, [&] { warm.solveFrame(p.T.col(f), p.present.col(f).data(), W, info.data(), true); });
    for (int k = 0; k < K; ++k) {
      warm_iterations += info[k].iterations;
      not_converged += info[k].status != solver::SolveStatus::converged;
      max_batch_difference =
          std::max(max_batch_difference, (W.col(k) - s.reference.col(f).segment(k * s.nb, s.nb)).cwiseAbs().maxCoeff());
    }
  }
  // ours, cold: every frame from the neutral pose
  solver::BlendSolver cold;
  cold.setup(p.S, p.A, {});
  for (int f = 0; f < s.frames; ++f) {
    cold_times.time(K, [&] { cold.solveFrame(p.T.col(f), p.present.col(f).data(), W, info.data(), false); });
    for (int k = 0; k < K; ++k) {
      cold_iterations += info[k].iterations;
      not_converged += info[k].status != solver::SolveStatus::converged;
      max_cold_gap = std::max(max_cold_gap, std::abs(info[k].objective - s.reference_objective(k, f)) /
                                                std::max(std::abs(s.reference_objective(k, f)), kTiny));
    }
  }
  // ours, batch: solveFrames on one thread over the whole take (a mean only: one call)
  solver::BlendSolver batch;
  batch.setup(p.S, p.A, {});
  Eigen::MatrixXd W_all(s.nb * K, s.frames);
  const auto batch_begin = Clock::now();
  batch.solveFrames(p.T, p.present, W_all, nullptr, 1);
  const double batch_us = 1e6 * seconds(batch_begin, Clock::now()) / region_frames;

  // the peers on every stride-th frame, warm-started from the optimum of the frame before
  const std::vector<int> frames = peerFrames(s, g_options.peer_stride);
  const double peer_region_frames = static_cast<double>(frames.size()) * K;
  FrameTimes alglib_times, dlib_times;
  std::vector<double> ours_subset_us;
  double gap_max_abs = 0.0, gap_most_positive = -std::numeric_limits<double>::infinity();
  double gap_most_negative = std::numeric_limits<double>::infinity(), dlib_gap_max_abs = 0.0;
  double alglib_infeasibility = 0.0, dlib_iterations = 0.0;
  int alglib_failures = 0, dlib_capped = 0;
  AlglibFrames alglib(s, g_options.alglib, alglibEps());
  DlibFrames dlib(s);
  for (int f : frames) {
    ours_subset_us.push_back(warm_times.wall[f]);
    alglib.prepare(f);
    alglib_times.time(K, [&] { alglib_failures += alglib.solve(f); });
    dlib.prepare(f);
    dlib_times.time(K, [&] { dlib_capped += dlib.solve(f); });
    dlib_iterations += dlib.iterations();
    for (int k = 0; k < K; ++k) {
      const auto ours = s.reference.col(f).segment(k * s.nb, s.nb);
      const auto theirs = alglib.solution().col(k);
      alglib_infeasibility = std::max({alglib_infeasibility, -theirs.minCoeff(), theirs.sum() - 1.0});
      const double f_ours = s.objective(k, f, ours), f_alglib = s.objective(k, f, theirs);
      const double gap = (f_ours - f_alglib) / std::max(std::abs(f_alglib), kTiny);
      gap_max_abs = std::max(gap_max_abs, std::abs(gap));
      gap_most_positive = std::max(gap_most_positive, gap);
      gap_most_negative = std::min(gap_most_negative, gap);
      const double f_dlib = s.objective(k, f, dlib.solution().col(k));
      dlib_gap_max_abs = std::max(dlib_gap_max_abs, std::abs(f_ours - f_dlib) / std::max(std::abs(f_dlib), kTiny));
    }
  }
  const double warm_median = median(warm_times.wall), alglib_median = median(alglib_times.wall);

  std::printf(
      "{\"shapes\": %d, \"markers\": %d, \"regions\": %d, \"frames\": %d, \"warm_us_per_region_frame\": %.4g, "
      "\"cold_us_per_region_frame\": %.4g, \"alglib_us_per_region_frame\": %.4g, \"dlib_us_per_region_frame\": %.4g, "
      "\"speedup_vs_alglib\": %.4g, \"max_objective_gap_vs_alglib\": %.3e}\n",
      s.nb, s.nm, K, s.frames, warm_median, median(cold_times.wall), alglib_median, median(dlib_times.wall),
      alglib_median / warm_median, gap_max_abs);
  std::fflush(stdout);

  FILE* e = stderr;
  std::fprintf(e, "solver_bench: medians over frames of (frame time / %d regions), steady clock, one thread; in\n", K);
  std::fprintf(e, "  brackets the same median in thread CPU time (immune to preemption by other processes)\n");
  std::fprintf(e, "  ours warm  solveFrame, all %d frames: median %.3f us [%.3f], mean %.3f us, %.2f iterations\n",
               s.frames, warm_median, median(warm_times.cpu), mean(warm_times.wall), warm_iterations / region_frames);
  std::fprintf(e, "  ours warm  solveFrames(threads = 1), one call over the take: mean %.3f us\n", batch_us);
  std::fprintf(e, "  ours cold  solveFrame(warm = false): median %.3f us [%.3f], mean %.3f us, %.2f iterations\n",
               median(cold_times.wall), median(cold_times.cpu), mean(cold_times.wall), cold_iterations / region_frames);
  std::fprintf(e, "  peers on every %d-th frame (%zu frames, %.0f region-frames); ours warm on them: median %.3f us\n",
               g_options.peer_stride, frames.size(), peer_region_frames, median(ours_subset_us));
  std::fprintf(e, "  ALGLIB minqp %s (eps %g): median %.1f us [%.1f], mean %.1f us, %d failed terminations\n",
               bench::alglibAlgorithmName(g_options.alglib), alglibEps(), alglib_median, median(alglib_times.cpu),
               mean(alglib_times.wall), alglib_failures);
  std::fprintf(e, "  dlib solve_qp_using_smo: median %.1f us [%.1f], mean %.1f us, %.0f SMO iterations, %d capped\n",
               median(dlib_times.wall), median(dlib_times.cpu), mean(dlib_times.wall),
               dlib_iterations / peer_region_frames, dlib_capped);
  std::fprintf(e,
               "  objective gap (ours - ALGLIB) / ALGLIB, full least-squares objective: max |gap| %.3e, most positive "
               "%.3e, most negative %.3e (negative: ours is lower); ALGLIB max infeasibility %.1e\n",
               gap_max_abs, gap_most_positive, gap_most_negative, alglib_infeasibility);
  std::fprintf(e, "  objective gap vs dlib: max |gap| %.3e\n", dlib_gap_max_abs);
  std::fprintf(e,
               "  checks: %d region-frames not converged, solveFrame vs solveFrames max |dw| %.1e, cold vs warm max "
               "relative objective difference %.1e\n",
               not_converged + s.reference_not_converged, max_batch_difference, max_cold_gap);
  std::fprintf(e, "  wall clock %.1f s\n", seconds(wall_begin, Clock::now()));
  return 0;
}

// [SECTION] Google Benchmark table: means per region-frame

void setRegionFrameCounters(benchmark::State& state, double frames_per_iteration) {
  const double region_frames = static_cast<double>(state.iterations()) * frames_per_iteration * scenario().regions;
  state.counters["per_region_frame"] =
      benchmark::Counter(region_frames, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(static_cast<int64_t>(region_frames));
}

// Our solver, one frame per iteration, walking the take in order (the warm start chains frame to frame).
void BM_BlendSolver_solveFrame(benchmark::State& state, bool warm) {
  const Scenario& s = scenario();
  solver::BlendSolver solver;
  solver.setup(s.problem.S, s.problem.A, {});
  Eigen::MatrixXd W(s.nb, s.regions);
  std::vector<solver::SolveInfo> info(s.regions);
  int f = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    solver.solveFrame(s.problem.T.col(f), s.problem.present.col(f).data(), W, info.data(), warm);
    benchmark::DoNotOptimize(W.data());
    for (const auto& i : info)
      iterations += i.iterations;
    f = (f + 1) % s.frames;
  }
  setRegionFrameCounters(state, 1.0);
  state.counters["iterations"] = benchmark::Counter(iterations / s.regions, benchmark::Counter::kAvgIterations);
}

// Our solver's batch path: one second of the take (120 frames) per iteration.
void BM_BlendSolver_solveFrames(benchmark::State& state) {
  const Scenario& s = scenario();
  const int threads = static_cast<int>(state.range(0)), chunk = 120;
  solver::BlendSolver solver;
  solver.setup(s.problem.S, s.problem.A, {});
  Eigen::MatrixXd W(s.nb * s.regions, chunk);
  int begin = 0;
  for (auto _ : state) {
    solver.solveFrames(s.problem.T.middleCols(begin, chunk), s.problem.present.middleCols(begin, chunk), W, nullptr,
                       threads);
    benchmark::DoNotOptimize(W.data());
    begin = (begin + chunk) % (s.frames - chunk + 1);
  }
  setRegionFrameCounters(state, chunk);
}

template <class Frames>
void runPeer(benchmark::State& state, Frames& peer) {
  const Scenario& s = scenario();
  const std::vector<int> frames = peerFrames(s, g_options.peer_stride);
  size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    peer.prepare(frames[i]);
    state.ResumeTiming();
    benchmark::DoNotOptimize(peer.solve(frames[i]));
    i = (i + 1) % frames.size();
  }
  setRegionFrameCounters(state, 1.0);
}

void BM_Alglib_minqp(benchmark::State& state) {
  AlglibFrames peer(scenario(), g_options.alglib, alglibEps());
  runPeer(state, peer);
}

void BM_Dlib_solve_qp_using_smo(benchmark::State& state) {
  DlibFrames peer(scenario());
  runPeer(state, peer);
}

void registerBenchmarks() {
  benchmark::RegisterBenchmark("BlendSolver/solveFrame/warm", BM_BlendSolver_solveFrame, true)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BlendSolver/solveFrame/cold", BM_BlendSolver_solveFrame, false)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("BlendSolver/solveFrames/warm", BM_BlendSolver_solveFrames)
      ->Arg(1)
      ->Arg(2)
      ->ArgName("threads")
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  const std::string alglib = std::string("ALGLIB/minqp_") + bench::alglibAlgorithmName(g_options.alglib) + "/warm";
  benchmark::RegisterBenchmark(alglib.c_str(), BM_Alglib_minqp)->Unit(benchmark::kMicrosecond)->UseRealTime();
  benchmark::RegisterBenchmark("dlib/solve_qp_using_smo/warm", BM_Dlib_solve_qp_using_smo)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();
}

// Removes our own flags from argv so that Google Benchmark never sees them; false on a malformed flag.
bool parseOptions(int& argc, char** argv) {
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--summary-json") {
      g_options.summary_json = true;
    } else if (arg == "--peer-stride" && i + 1 < argc) {
      g_options.peer_stride = std::atoi(argv[++i]);
      if (g_options.peer_stride < 1) return false;
    } else if (arg == "--alglib" && i + 1 < argc) {
      const std::string name = argv[++i];
      bool found = false;
      for (auto a :
           {bench::AlglibAlgorithm::dense_ipm, bench::AlglibAlgorithm::bleic, bench::AlglibAlgorithm::dense_aul})
        if (name == bench::alglibAlgorithmName(a)) {
          g_options.alglib = a;
          found = true;
        }
      if (!found) return false;
    } else if (arg == "--alglib-eps" && i + 1 < argc) {
      g_options.alglib_eps = std::atof(argv[++i]);
      if (!(g_options.alglib_eps > 0.0)) return false;
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  return true;
}

} // namespace

int main(int argc, char** argv) {
  if (!parseOptions(argc, argv)) {
    std::fprintf(stderr, "usage: solver_bench [--summary-json] [--peer-stride N >= 1] [--alglib "
                         "dense_ipm|bleic|dense_aul] [--alglib-eps E] "
                         "[benchmark flags]\n");
    return 2;
  }
  try {
    if (g_options.summary_json) return runSummary();
    registerBenchmarks();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  } catch (const alglib::ap_error& error) {
    std::fprintf(stderr, "solver_bench: ALGLIB failed: %s\n", error.msg.c_str());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "solver_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
