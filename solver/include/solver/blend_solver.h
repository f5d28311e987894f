#pragma once
// BlendSolver: the paper's per-region blendshape weight solve (Eq. 1 for one region of weight 1, Eq. 2 per mask).
//
// For region k and one frame, with x = (w_1..w_nb) the non-neutral weights and w_0 = 1 - sum x (simplex) or 1 (box):
//
//   min_x  sum_q a_kq^2 || (S_0 + D x - t)_q ||^2 + damping ||x||^2 + smoothing ||x - x_prev||^2
//   s.t.   x >= 0 and sum x <= 1   (Constraint::simplex, i.e. w >= 0, sum_{i>=0} w_i = 1)
//     or   0 <= x <= 1             (Constraint::box)
//
// where D = [S_1 - S_0, ..., S_nb - S_0] are the pose deltas (damping and smoothing in the targets' squared units, or
// relative to the region's data term: Regularization), q runs over the frame's present markers and x_prev
// is the previous frame's solution. (For the simplex this is exactly min ||S w - t||^2 over the simplex.)
//
// Set-up (once per rig and mask set) validates, then precomputes G_k = D^T A_k^2 D (+ regularisation) per region,
// restricted to the shapes the region may use (setup's `allowed`) that move at least one of its weighted markers.
// Without smoothing, the weight of a shape that touches no weighted marker changes nothing but sum x (and damping), so
// 0 is optimal for it (the only optimum with damping, the sparsest one otherwise): it is fixed at 0 and left out of the
// region's QP. Per frame: the residuals r_q = (t - S_0)_q shared by all regions, c_k = sum_q a_kq^2 D_q,s^T r_q over
// the region's weighted markers (one product with a matrix precomputed per region), then an active-set solve
// warm-started from the last frame's weights and working set. Missing markers downdate G_k by their rank-3 terms.
// Nothing allocates per frame.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/active_set_qp.h"
#include "solver/settings.h"
#include "solver/solve_info.h"

namespace solver {

// #shapes by #regions flags.
using ShapeMask = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

class BlendSolver {
public:
  // Validates and precomputes.
  // @param[in] S  3*#markers by (#shapes+1): column i holds the stabilized markers of training pose i (x0,y0,z0,x1,..),
  //               the neutral pose first. Finite, #shapes >= 1, #markers >= 1.
  // @param[in] A  #markers by #regions: a_kq >= 0, marker q's weight in region k (the global solve: one column of 1s)
  // @param[in] settings  validated with validateSettings
  // @return an empty string, or one message saying what is wrong (naming the index and the value).
  std::string setup(const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& A,
                    const Settings& settings);
  // Same, with the shapes each region may use.
  // @param[in] allowed  #shapes by #regions, nonzero = shape i takes part in region k's solve; a shape that does not
  //                     is fixed at 0 there (even with smoothing). Empty = every shape in every region.
  std::string setup(const Eigen::Ref<const Eigen::MatrixXd>& S, const Eigen::Ref<const Eigen::MatrixXd>& A,
                    const Settings& settings, const ShapeMask& allowed);

  int markerCount() const { return marker_count_; }
  int shapeCount() const { return shape_count_; } // #shapes, the non-neutral poses
  int regionCount() const { return region_count_; }
  const Settings& settings() const { return settings_; }
  // Region k's damping and smoothing of each shape in its QP (regionShapes()), in the targets' squared units: the
  // settings' values, times the shape's data term G_ii for Regularization::relative.
  const Eigen::VectorXd& damping(int region) const { return regions_[region].damping; }
  const Eigen::VectorXd& smoothing(int region) const { return regions_[region].smoothing; }
  const std::vector<int>& regionShapes(int region) const { return regions_[region].shapes; }

  // Forgets the warm start: every region restarts from the neutral pose (x = 0).
  void reset();
  // Sets region k's previous-frame weights (the warm start and the smoothing anchor); the working set is inferred.
  // @param[in] x  #shapes feasible weights
  void setPrevious(int region, const Eigen::Ref<const Eigen::VectorXd>& x);
  const Eigen::VectorXd& previous(int region) const { return regions_[region].x; }

  // Solves one frame for every region.
  // @param[in]  t        3*#markers target positions, in the units of S
  // @param[in]  present  #markers flags (nonzero = present), or nullptr when every marker is present. A marker that
  //                      is not present drops out of the objective whatever its coordinates.
  // @param[out] W        #shapes by #regions: column k is region k's non-neutral weights
  // @param[out] info     #regions entries (may be nullptr)
  // @param[in]  warm     false = cold start from the neutral pose (benchmarks and checks)
  // @return SolveError::none, or non_finite_target when a present marker has a NaN/Inf coordinate (W untouched).
  SolveError solveFrame(const Eigen::Ref<const Eigen::VectorXd>& t, const std::uint8_t* present,
                        Eigen::Ref<Eigen::MatrixXd> W, SolveInfo* info, bool warm = true);

  // Solves consecutive frames, carrying the warm start and smoothing anchor from frame to frame and from the previous
  // call. Regions are independent, so they run on separate threads; the results are bit-identical for any
  // thread count.
  // @param[in]  T        3*#markers by #frames targets
  // @param[in]  present  #markers by #frames flags, or an empty matrix when all are present
  // @param[out] W        (#shapes*#regions) by #frames; rows k*#shapes..(k+1)*#shapes-1 hold region k
  // @param[out] info     #regions by #frames entries, region-major per frame (info[f * #regions + k]); may be null
  // @param[in]  threads  worker threads, 0 = hardware concurrency
  // @return SolveError::none, or the first error; frames with errors keep the previous frame's weights.
  SolveError solveFrames(const Eigen::Ref<const Eigen::MatrixXd>& T,
                         const Eigen::Ref<const Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>>& present,
                         Eigen::Ref<Eigen::MatrixXd> W, SolveInfo* info, int threads = 0);

private:
  // Region k's QP lives on its #s shapes (all #shapes with smoothing): x_s = x(shapes).
  struct RegionState {
    std::vector<int> shapes;             // #s: the shapes in the QP, increasing
    Eigen::VectorXd damping, smoothing;  // #s: per shape, in the targets' squared units
    bool smooths = false;                // smoothing is on and the QP has shapes
    Eigen::MatrixXd deltas;              // #s by 3*#markers: the rows of D^T for those shapes (for the downdates)
    Eigen::MatrixXd G;                   // D_s^T A^2 D_s + (damping + smoothing) I, #s by #s
    Eigen::MatrixXd Q;                   // G downdated for the missing markers flagged in q_missing
    std::vector<std::uint8_t> q_missing; // #markers: the weighted markers Q leaves out (valid when q_valid)
    bool q_valid = false;
    int last_q = -1;           // the matrix of the last solve: 0 = G, 1 = Q (as it is now), -1 = none yet
    Eigen::VectorXd a2;        // #markers squared marker weights
    std::vector<int> weighted; // #w: the markers with a2 > 0, increasing
    double weight_total = 0.0; // sum of a2 over them
    Eigen::MatrixXd E;         // #s by 3*#w: column block j = a_q^2 D_q,s^T for q = weighted[j], so c = E r_w
    Eigen::VectorXd rw;        // 3*#w: the weighted markers' residuals of the current frame
    Eigen::VectorXd c;         // #s linear term of the current frame
    Eigen::VectorXd x;         // #shapes: the last solution (zero outside shapes), the smoothing anchor
    Eigen::VectorXd xs;        // #s: x(shapes), the warm start
    Eigen::VectorXd anchor;    // #s: the smoothing anchor of the current solve (the previous frame's xs)
    WorkingSet ws;             // over the #s shapes
    ActiveSetQp qp;
  };
  // The per-frame quantities shared by every region.
  struct FrameProjection {
    Eigen::VectorXd r;     // 3*#markers: r_q = (t - S_0)_q, zero for missing markers
    int present_count = 0; // markers present in the frame
  };

  bool project(const double* t, const std::uint8_t* present, FrameProjection& out) const;
  void solveRegion(int k, const FrameProjection& frame, const std::uint8_t* present, bool warm, double* w_out,
                   SolveInfo* info);

  Settings settings_;
  int marker_count_ = 0, shape_count_ = 0, region_count_ = 0, max_iterations_ = 0;
  Eigen::MatrixXd deltas_;  // #shapes by 3*#markers: D^T, so marker q's 3 columns are contiguous
  Eigen::VectorXd neutral_; // 3*#markers S_0
  std::vector<RegionState> regions_;
  FrameProjection frame_;              // workspace of solveFrame
  std::vector<FrameProjection> chunk_; // workspace of solveFrames
};

} // namespace solver
