#pragma once
// How the rig's solved weights become the 52 ARKit columns of a Live Link Face CSV.
#include <string>
#include <utility>
#include <vector>

#include "engine/solve/region_rig.h"
#include "engine/solve/take_weights.h"

namespace engine {

struct LiveLinkColumn {
  int shape = -1; // the rig shape feeding this ARKit column (the left one of a pair, rule 4), or -1 (stays 0)
  // The column's value is sum of coefficient * W(row, frame): rows of TakeWeights::W (k * #shapes + shape), with
  // coefficients that sum to 1.
  std::vector<std::pair<int, double>> terms;
};

struct LiveLinkMapping {
  std::vector<LiveLinkColumn> columns;       // 52, in arkitShapes() order
  std::vector<std::string> unmatched_shapes; // rig shapes that feed no column, in rig order
  std::vector<std::string> notes;            // decisions worth a warning (a side with no region, ...)
};

// Matches the rig's shape names to the ARKit names, case-insensitively, and decides which regions' weights feed each
// column. For ARKit column c (arkitShapes()):
//   1. a shape named c ("eyeBlinkLeft", "JAWOPEN"), else
//   2. for a sided c, a shape named <base>_L / <base>_R / <base>_Left / <base>_Right of c's side ("eyeBlink_L",
//      the ICT FaceKit convention), is read over every region;
//   3. else for a sided c, a shape named <base> without a side ("eyeBlink") is read over the regions of c's side
//      (regionSide(); every region when none has that side, with a note);
//   4. for a side-less c, shapes <c>_L and <c>_R (or _Left/_Right) together: the mean of the two, over every region
//      (ICT's browInnerUp_L/_R feed BrowInnerUp).
// A localized column mixes its shape's region weights w_k with the least-squares coefficients
//   c_k = sum_v rho(v) r_k(v) |delta(v)|^2 / sum_v rho(v)^2 |delta(v)|^2,   rho(v) = sum of r_j(v) over the regions
//   used,
// the single weight w that best reproduces sum_k r_k(v) w_k delta(v) with w rho(v) delta(v) (so equal region weights
// give that weight back). Without a rig, or when the shape has no delta there, it is the plain mean. A global solve
// has one region: its weight, unchanged.
// @param[in] weights  the solved take (its region and shape names)
// @param[in] rig      the region rig of the same project and mode (for r_k(v) and the deltas), or nullptr
LiveLinkMapping liveLinkMapping(const TakeWeights& weights, const RegionRig* rig);

} // namespace engine
