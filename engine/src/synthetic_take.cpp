#include "engine/sample/synthetic_take.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <random>

namespace engine {

Take synthesizeTake(const Mesh::RowsX3f& neutral, const std::vector<Mesh::RowsX3f>& deltas,
                    const Eigen::MatrixXd& weights, const std::vector<SyntheticMarker>& markers,
                    const SyntheticTakeSpec& spec) {
  assert(weights.rows() == static_cast<Eigen::Index>(deltas.size()) && "one weight row per delta");
  assert((spec.head_motion.empty() || spec.head_motion.size() == static_cast<size_t>(weights.cols())) &&
         "head motion must cover every frame");
  const int frames = static_cast<int>(weights.cols());
  const int count = static_cast<int>(markers.size());
  Take take;
  take.rate = spec.rate;
  for (const auto& m : markers)
    take.labels.push_back(m.label);
  take.positions.resize(3 * count, frames);
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.noise_mm > 0.0 ? spec.noise_mm : 1.0);
  for (int f = 0; f < frames; ++f) {
    for (int m = 0; m < count; ++m) {
      const int v = markers[m].vertex;
      Eigen::Vector3d p = neutral.row(v).transpose().cast<double>();
      for (size_t i = 0; i < deltas.size(); ++i) {
        const double w = weights(static_cast<Eigen::Index>(i), f);
        if (w != 0.0) p += w * deltas[i].row(v).transpose().cast<double>();
      }
      p *= spec.millimetres_per_unit;
      if (!spec.head_motion.empty()) p = spec.head_motion[f].apply(p);
      if (spec.noise_mm > 0.0) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      take.positions.block<3, 1>(3 * m, f) = p.cast<float>();
    }
  }
  for (const auto& o : spec.occlusions)
    for (int f = std::max(0, o.first); f <= std::min(frames - 1, o.last); ++f)
      take.positions.block<3, 1>(3 * o.marker, f).setConstant(Take::kMissing);
  return take;
}

std::vector<solver::RigidTransform> wobblingHeadMotion(int frames, double rate, const Eigen::Vector3d& pivot_mm,
                                                       double max_degrees, double max_mm) {
  std::vector<solver::RigidTransform> motion(static_cast<size_t>(frames));
  const double max_radians = max_degrees * M_PI / 180.0;
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate;
    // incommensurate frequencies so the motion never repeats exactly within a take
    const double yaw = max_radians * std::sin(2.0 * M_PI * 0.13 * t);
    const double pitch = 0.6 * max_radians * std::sin(2.0 * M_PI * 0.21 * t + 1.0);
    const double roll = 0.4 * max_radians * std::sin(2.0 * M_PI * 0.17 * t + 2.0);
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const Eigen::Vector3d shift(max_mm * std::sin(2.0 * M_PI * 0.11 * t),
                                0.5 * max_mm * std::sin(2.0 * M_PI * 0.07 * t),
                                0.7 * max_mm * std::sin(2.0 * M_PI * 0.05 * t + 0.5));
    motion[f].R = R;
    motion[f].t = pivot_mm - R * pivot_mm + shift;
  }
  return motion;
}

} // namespace engine
