#pragma once
// Head stabilization: every frame is rigidly aligned (Kabsch, no scale) so that its visible head markers best match
// the head markers of the basis neutral frame.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "solver/rigid_align.h"

namespace engine {

// Marker columns of a take, matched to a project's face and head markers by label.
struct TakeBinding {
  std::vector<int> face; // #face markers: column in the take
  std::vector<int> head; // #head markers: column in the take
};

// Matches labels exactly, or else by the part after a subject prefix ("Actor:F01" matches "F01").
// @return ok, or an error naming the take file and the first project marker the take lacks entirely.
Status bindTake(const Take& take, const std::string& file, const std::vector<std::string>& face_markers,
                const std::vector<std::string>& head_markers, TakeBinding& out);

enum class StabilizeResult {
  ok,              // aligned (or no head markers in the project: nothing to remove)
  too_few_head,    // fewer than 3 head markers visible: the frame is not solved
  degenerate_head, // the visible head markers are collinear: the frame is not solved
};

class HeadStabilizer {
public:
  // @param[in] reference  3 by #head markers: the basis neutral frame's head markers (empty = no stabilization)
  explicit HeadStabilizer(Eigen::Matrix3Xd reference = {}) : reference_(std::move(reference)) {}
  bool enabled() const { return reference_.cols() > 0; }
  const Eigen::Matrix3Xd& reference() const { return reference_; }

  // Stabilizes one frame's face markers.
  // @param[in]  take     the take
  // @param[in]  binding  its marker columns
  // @param[in]  frame    0-based frame
  // @param[out] t        3*#face markers, stabilized positions (mm); NaN where a face marker is missing
  // @param[out] present  #face markers flags
  // @param[out] visible_head  head markers visible in this frame
  // @param[out] head_rms      RMS distance (mm) of the aligned visible head markers to the reference: how rigid the
  //                           head markers were in this frame (0 without stabilization, NaN when not aligned)
  StabilizeResult stabilize(const Take& take, const TakeBinding& binding, int frame, Eigen::Ref<Eigen::VectorXd> t,
                            std::uint8_t* present, int* visible_head = nullptr, double* head_rms = nullptr) const;

private:
  Eigen::Matrix3Xd reference_;
};

} // namespace engine
