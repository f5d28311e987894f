#pragma once
// Take: the marker trajectories of one mocap file (C3D, TRC or CSV), in file order and millimetres.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace engine {

// The frame rates a reader accepts (frames per second): below, the times of an hour-long take overflow or a take
// is a handful of frames; above, no mocap system records. Zero, negative, denormal and non-finite rates are errors.
constexpr double kMinTakeRate = 1e-3;
constexpr double kMaxTakeRate = 1e6;
inline bool usableTakeRate(double rate) {
  return rate >= kMinTakeRate && rate <= kMaxTakeRate;
}

struct Take {
  std::vector<std::string> labels; // #markers labels, in file order (subject prefixes kept as in the file)
  double rate = 0.0;               // frames per second (> 0 for a valid take)
  int first_frame = 0;             // the file's own number for frame 0 (C3D header first frame, TRC Frame#)
  // positions: 3*#markers by #frames, millimetres; column f holds frame f as x0,y0,z0,x1,y1,z1,...
  // A missing sample (occluded, invalid residual, empty field) is NaN in all three coordinates.
  // float matches the precision of C3D files and halves memory for hour-long takes.
  Eigen::MatrixXf positions;

  int markerCount() const { return static_cast<int>(labels.size()); }
  int frameCount() const { return static_cast<int>(positions.cols()); }
  bool present(int frame, int marker) const { return !std::isnan(positions(3 * marker, frame)); }
  Eigen::Vector3f position(int frame, int marker) const { return positions.block<3, 1>(3 * marker, frame); }
  // Index of a label in `labels`, or -1 when the take has no such marker.
  int markerIndex(const std::string& label) const {
    for (size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == label) return static_cast<int>(i);
    return -1;
  }
  static constexpr float kMissing = std::numeric_limits<float>::quiet_NaN();
};

} // namespace engine
