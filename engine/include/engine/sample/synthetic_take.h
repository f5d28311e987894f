#pragma once
// Synthetic takes: markers glued to mesh vertices, driven by known blendshape weights and a known head motion.
// The bundled sample's takes and the ground-truth tests are made this way.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/io/take.h"
#include "engine/project/mesh.h"
#include "solver/rigid_align.h"

namespace engine {

struct SyntheticMarker {
  std::string label;
  int vertex = 0; // the mesh vertex the marker sits on
};

struct SyntheticTakeSpec {
  double rate = 60.0;                 // frames per second
  double millimetres_per_unit = 10.0; // mesh units to take millimetres (the sample and ICT meshes are in cm)
  double noise_mm = 0.0;              // standard deviation of per-coordinate Gaussian noise
  std::uint64_t seed = 1;             // noise seed (deterministic)
  // #frames head motions applied to the whole head (in millimetres, after scaling); empty = none
  std::vector<solver::RigidTransform> head_motion;
  // (marker index, first frame, last frame): the marker is missing over that inclusive range
  struct Occlusion {
    int marker = 0, first = 0, last = 0;
  };
  std::vector<Occlusion> occlusions;
};

// Makes a take whose frame f has marker m at
//   head_motion[f]( millimetres_per_unit * (neutral(v_m) + sum_i weights(i, f) * deltas[i](v_m)) ) + noise.
// @param[in] neutral  #V by 3 rest positions
// @param[in] deltas   #shapes deltas (#V by 3 each), shape minus neutral
// @param[in] weights  #shapes by #frames
// @param[in] markers  labels and vertices, in take order
// @param[in] spec     rate, units, noise, head motion (#frames or empty), occlusions
Take synthesizeTake(const Mesh::RowsX3f& neutral, const std::vector<Mesh::RowsX3f>& deltas,
                    const Eigen::MatrixXd& weights, const std::vector<SyntheticMarker>& markers,
                    const SyntheticTakeSpec& spec);

// A smooth, bounded head motion for `frames` frames: rotation up to `max_degrees` about slowly changing axes through
// `pivot_mm`, translation up to `max_mm`. Deterministic.
std::vector<solver::RigidTransform> wobblingHeadMotion(int frames, double rate, const Eigen::Vector3d& pivot_mm,
                                                       double max_degrees, double max_mm);

} // namespace engine
