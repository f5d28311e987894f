#pragma once
// Head fit: how rigid the head markers really were. Stabilization assumes they move as one rigid body; real head
// markers slide with the skin (a forehead marker moves under a brow raise), and then every stabilized frame carries
// that error. These figures make a bad choice of head markers visible.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "engine/io/take.h"
#include "engine/solve/head_stabilizer.h"

namespace engine {

constexpr double kHeadFitThresholdMm = 2.0; // a frame whose head-marker RMS after alignment exceeds this is flagged
constexpr double kHeadRigidityThresholdMm = 2.0; // a head marker whose distances change more than this is not rigid

struct HeadFitStats {
  int aligned_frames = 0; // frames with a head-marker RMS (stabilized frames)
  double median_mm = 0.0; // median over those frames of the head-marker RMS after rigid alignment
  double max_mm = 0.0;
  int max_frame = -1;
  double threshold_mm = kHeadFitThresholdMm;
  int over_frames = 0;                        // frames over the threshold
  std::vector<std::pair<int, int>> over_runs; // their inclusive runs, ascending
};

// @param[in] head_rms      #frames head-marker RMS per frame (mm); NaN for frames that were not aligned
// @param[in] threshold_mm  the flag level
HeadFitStats headFitStats(const std::vector<float>& head_rms, double threshold_mm = kHeadFitThresholdMm);

// Per head marker, how much its distances to the other head markers change over the take: the median over the other
// markers of (99th - 1st percentile of the distance over the frames where both are visible), in mm. A rigid marker's
// figure is noise; one that slides with the skin stands out even when a second one slides too.
// @param[in] take     the take
// @param[in] binding  its head-marker columns (TakeBinding::head)
// @return #head markers figures (0 when fewer than 2 head markers)
std::vector<double> headMarkerDistanceChange(const Take& take, const TakeBinding& binding);

// "frames 10-12, 40, 57-60" for runs, with at most `limit` runs named.
std::string frameRunsText(const std::vector<std::pair<int, int>>& runs, int limit = 6);

// The warnings for a take: the head-marker fit (median, max, frames over the threshold) when any frame is over it,
// and each head marker whose distance change exceeds kHeadRigidityThresholdMm (one line for them all when most do).
// Empty when all is well.
std::vector<std::string> headFitWarnings(const HeadFitStats& stats, const std::vector<double>& distance_change,
                                         const std::vector<std::string>& head_markers);

// One line for a summary: "head-marker fit after alignment: median 0.8 mm, max 4.3 mm (frame 812)".
std::string headFitSummary(const HeadFitStats& stats);

} // namespace engine
