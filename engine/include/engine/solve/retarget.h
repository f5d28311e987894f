#pragma once
// Retargeting: the project's basis, marker weights and stabilization, set up once, then whole takes solved frame by
// frame (streamed in chunks, so an hour-long take never holds its weights in memory).
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "engine/project/project.h"
#include "engine/project/rig.h"
#include "engine/solve/head_stabilizer.h"
#include "solver/blend_solver.h"

namespace engine {

// CLI flags that override the project's solver block.
struct RetargetOverrides {
  std::optional<SolveMode> mode;
  std::optional<solver::Constraint> constraint;
  std::optional<double> damping;
  std::optional<double> smoothing;
  std::optional<solver::Regularization> regularization;
  std::optional<double> min_influence;
};

// Takes read from disk, shared by the basis poses and the performance takes (a training take is read once).
class TakeCache {
public:
  // @return the take, or nullptr with `status` set.
  const Take* get(const std::filesystem::path& path, Status& status);
  // Frees the take read from `path` (pointers from get() to it become invalid); nothing when it is not cached.
  void release(const std::filesystem::path& path) { takes_.erase(path); }

private:
  std::map<std::filesystem::path, std::unique_ptr<Take>> takes_;
};

// Everything the per-frame solve needs, built from a project.
struct RetargetSetup {
  SolveMode mode = SolveMode::localized;
  solver::Settings settings;
  std::vector<std::string> region_names; // #regions: the project's masks in order, or {"global"}
  std::vector<std::string> shape_names;  // #shapes: the rig's shapes in order
  std::vector<std::string> face_markers; // #markers
  std::vector<std::string> head_markers;
  Eigen::MatrixXd S;          // 3*#markers by (#shapes+1): stabilized basis poses, neutral first, millimetres
  Eigen::MatrixXd A;          // #markers by #regions: m_k(q) (localized) or 1 (global)
  double min_influence = 0.0; // the threshold `solved` was made with
  Eigen::MatrixXd influence;  // #regions by #shapes region influence I(k, i); empty when not computed (global, or
                              // min_influence 0 without include/exclude lists)
  solver::ShapeMask solved;   // #shapes by #regions: the shapes each region solves; empty = every shape everywhere
  HeadStabilizer stabilizer;

  int markerCount() const { return static_cast<int>(face_markers.size()); }
  int shapeCount() const { return static_cast<int>(shape_names.size()); }
  int regionCount() const { return static_cast<int>(region_names.size()); }
  // Whether region k solves shape i (its weight there is 0 when not).
  bool solves(int region, int shape) const { return solved.size() == 0 || solved(shape, region) != 0; }
};

// The part of the set-up that depends on the project's basis, not on its masks: the solver settings (project values,
// then overrides), the names, the basis S and the stabilizer (buildBasis()). The region layout (A, region names,
// solved shapes) is left empty, for setRegions(); the studio keeps this while the masks are painted.
// @param[in] rig  the loaded rig for "rig" poses; nullptr loads it when a pose needs it
Status prepareBasisSetup(const Project& project, const RetargetOverrides& overrides, TakeCache& cache,
                         RetargetSetup& out, const Rig* rig = nullptr);

// Completes a set-up with its regions: the per-marker region weights A (#markers by #regions), the region names, the
// shapes each region solves (#shapes by #regions, empty = every shape everywhere) and the influence they came from
// (may be empty). Checks them with the solver.
// @return ok, or an error naming `file` (sizes that do not fit, or what the solver set-up refuses)
Status setRegions(RetargetSetup& setup, Eigen::MatrixXd A, std::vector<std::string> region_names,
                  solver::ShapeMask solved, Eigen::MatrixXd influence, const std::string& file);
// The global solve's one region: A all ones, named "global".
Status setGlobalRegion(RetargetSetup& setup, const std::string& file);

// prepareBasisSetup() and setRegions() for a project as saved: builds the basis (averaging frame ranges, stabilizing
// every basis frame), the per-marker region weights from the
// masks and the neutral mesh's paintable UVs, the shapes each region solves (region influence, loading the whole rig
// when min_influence > 0 or a mask lists shapes), and the solver settings (project values, then overrides).
// @return ok, or an error naming the file and the problem (a missing face marker in a basis frame names the pose and
//         the marker; a frame out of range names the pose, the frame or the whole range, and the take's frame count).
Status prepareRetarget(const Project& project, const RetargetOverrides& overrides, TakeCache& cache,
                       RetargetSetup& out);

// The training session's stabilized poses: column i of S holds pose i's face markers (neutral first, then the rig's
// shapes; frame ranges averaged), every frame aligned to the head markers of the basis neutral frame.
// @param[in]  neutral_only  build only the neutral column (for marker placement)
// @param[out] S             3*#face markers by (#shapes+1), or by 1 with neutral_only
// @param[out] stabilizer    holds the neutral frame's head markers as the reference
// @param[in]  rig           the loaded rig for "rig" poses; nullptr loads it when a pose needs it
// A "rig" pose is S_0 + D_i (rig_marker_poses.h): the neutral column plus the shape's predicted displacement.
Status buildBasis(const Project& project, TakeCache& cache, bool neutral_only, Eigen::MatrixXd& S,
                  HeadStabilizer& stabilizer, const Rig* rig = nullptr);

// Per-marker region weights m_k(q) for the project's masks (the marker-weights command and the localized solve).
// @param[out] weights  #face markers by #masks
Status projectMarkerWeights(const Project& project, Eigen::MatrixXd& weights);

struct RetargetSummary {
  int frames = 0;
  int unsolved_frames = 0;        // frames not solved (their weights repeat the previous frame's):
  int too_few_head_frames = 0;    //   of them, frames with fewer than 3 visible head markers
  int collinear_head_frames = 0;  //   of them, frames whose visible head markers are collinear
  int iteration_limit_solves = 0; // region-frames that stopped at the iteration limit
  // The fit: the weighted marker residual sqrt(sum_q a_kq^2 |(S w_k - t)_q|^2 / sum_q a_kq^2) of a region-frame, in
  // mm, counted only where the region weights some present marker (a region painted where no marker is fits nothing).
  double mean_fit_rms = 0.0;               // mean over those region-frames
  std::vector<double> region_fit_rms;      // #regions: the mean over that region's frames; NaN when it has none
  std::vector<int> region_fit_frames;      // #regions: how many frames each mean is over
  std::vector<int> unsolved_frame_indices; // 0-based take frames that were not solved, ascending
  // #frames head-marker RMS after rigid alignment (mm), NaN where not aligned; empty without head markers
  std::vector<float> head_rms;
};

// Receives solved frames in order: W is (#shapes*#regions) by count, region-major (rows k*#shapes.. for region k);
// frame `first` is W's column 0. Returns an empty string to go on, or a message to stop with.
using WeightSink = std::function<std::string(int first, const Eigen::MatrixXd& W)>;
// Told the fraction done, from 0 to 1.
using Progress = std::function<void(double)>;

// Solves every frame of a take.
// @param[in] setup  from prepareRetarget
// @param[in] take   the take (markers matched by label)
// @param[in] file   the take's file, for messages
// @param[in] sink   receives the weights, chunk by chunk
// @return ok, or an error naming the file (a marker the take lacks entirely, or what the sink said).
Status retargetTake(const RetargetSetup& setup, const Take& take, const std::string& file, const WeightSink& sink,
                    RetargetSummary* summary = nullptr, const Progress& progress = {}, int threads = 0);

// Writes a weight CSV: `frame,time,<region>/<shape>,...`, one row per take frame, shortest round-trip digits
// (at least 9 significant digits of precision). Atomic: on failure no partial file is left behind.
Status retargetToCsv(const RetargetSetup& setup, const Take& take, const std::string& take_file,
                     const std::filesystem::path& out, RetargetSummary* summary = nullptr,
                     const Progress& progress = {});

} // namespace engine
