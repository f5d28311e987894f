#pragma once
// Basis suggestion: where in a range-of-motion take the actor holds each rig shape.
//
// Shape i's predicted marker displacement p_i (from the rig, see rig_marker_poses.h) is matched against every
// stabilized frame's displacement d_f from the neutral frame. The actor's amplitude need not equal the rig's, so a
// frame is judged by direction and by its own amplitude along p_i:
//   cosine   c_f = d_f . p_i / (|d_f| |p_i|)        how much of the frame's motion is this shape's motion, with the
//                                                    marker noise (estimated from consecutive frames) taken out of
//                                                    |d_f|
//   amplitude a_f = d_f . p_i / |p_i|^2              how far along the shape the actor is (1 = the rig's amplitude)
// A frame that another rig shape explains clearly better (its cosine higher by 0.05) is not a candidate. Candidates are
// the frames with the largest max(c_f, 0)^4 a_f. Around each, the hold is the run of frames whose amplitude stays
// within `hold_tolerance` of the candidate's and whose cosine stays within 0.1 of it (a plateau, not a ramp); a hold
// shorter than `min_hold_s` counts half. The best hold wins; its score is the mean cosine over the hold, in [0, 1].
#include <Eigen/Core>
#include <string>
#include <vector>

namespace engine {

struct BasisSuggestionOptions {
  double rate = 60.0;            // frames per second of the take (for the time-based settings below)
  double min_score = 0.7;        // a best hold scoring below this is not a confident match
  double noise_mm = 0.5;         // frames whose largest marker displacement is below this are rest frames
  double hold_tolerance = 0.05;  // a hold's frames stay within this fraction of the peak's amplitude
  double min_hold_s = 0.1;       // holds shorter than this count half (a ramp or a spike, not a held pose)
  double max_hold_s = 1.0;       // a hold is cut to this length, centred on its peak
  double min_separation_s = 0.5; // candidates (and the runner-ups) are at least this far apart
};

struct BasisHold {
  int take = 0;              // which of the searched takes (see TakeBasisSuggestion); 0 for a single take
  int first = -1, last = -1; // inclusive 0-based frames; -1 when nothing matched
  double score = 0.0;        // mean cosine over the hold, [0, 1]
  double amplitude = 0.0;    // mean a_f over the hold
  bool valid() const { return first >= 0; }
};

struct ShapeSuggestion {
  int shape = -1;                    // column of the prediction matrix
  BasisHold best;                    // the chosen hold
  std::vector<BasisHold> runner_ups; // up to 2 other holds, best first
  bool confident = false;            // best.valid() and best.score >= min_score
  std::vector<int> overlaps;         // other suggestions (indices into the result) whose holds overlap this one
};

// Fills in ShapeSuggestion::overlaps: best holds in the same take whose frame ranges intersect.
void markOverlaps(std::vector<ShapeSuggestion>& suggestions);

// @param[in] displacement  3*#markers by #frames: stabilized frame minus neutral (mm); a column with any non-finite
//                          entry (a missing marker, an unstabilized frame) is never chosen and ends a hold
// @param[in] predicted     3*#markers by #shapes: each shape's predicted displacement (mm)
// @param[in] shapes        the prediction columns to match, in output order
// @param[in] options       see BasisSuggestionOptions
// @param[in] take          stamped into every hold (BasisHold::take)
// @return one suggestion per entry of `shapes`, with overlaps filled in.
std::vector<ShapeSuggestion> suggestBasis(const Eigen::MatrixXd& displacement, const Eigen::MatrixXd& predicted,
                                          const std::vector<int>& shapes, const BasisSuggestionOptions& options,
                                          int take = 0);

} // namespace engine
