#pragma once
// TakeWeights: a whole take's solved weights held in memory, with everything an exporter needs to describe them
// (names, rate, solver settings, unsolved frames). The CSV writer streams instead; every other format (glTF, Maya
// .anim, JSON, Live Link Face CSV) starts from this.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/status.h"
#include "engine/io/take.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"
#include "solver/blend_solver.h"
#include "solver/settings.h"

namespace engine {

struct TakeWeights {
  std::string project_file; // the project the weights were solved with ("" if none)
  std::string take_file;    // the take they were solved from
  double rate = 0.0;        // frames per second, > 0
  int first_frame = 0;      // the take's first frame number (C3D usually 1); frame j of W is first_frame + j
  SolveMode mode = SolveMode::localized;
  solver::Settings settings;
  std::vector<std::string> region_names; // #regions ("global" alone for the global solve)
  std::vector<std::string> shape_names;  // #shapes, the rig's order
  // (#regions * #shapes) by #frames, region-major: row k * #shapes + i is shape i's weight in region k.
  Eigen::MatrixXd W;
  RetargetSummary summary; // frames, unsolved frames (with their indices), mean residual
  // #shapes by #regions: the shapes each region solved (RetargetSetup::solved); empty = every shape. The others read
  // 0 and are not exported as glTF targets or .anim curves.
  solver::ShapeMask solved;

  int regionCount() const { return static_cast<int>(region_names.size()); }
  int shapeCount() const { return static_cast<int>(shape_names.size()); }
  int frameCount() const { return static_cast<int>(W.cols()); }
  double weight(int region, int shape, int frame) const { return W(region * shapeCount() + shape, frame); }
  bool solves(int region, int shape) const { return solved.size() == 0 || solved(shape, region) != 0; }
};

// Solves every frame of a take into memory (retargetTake() collecting its chunks).
// @param[in] setup      from prepareRetarget
// @param[in] project    the project (for its file name in the metadata)
// @param[in] take       the take
// @param[in] take_file  the take's file, for messages and metadata
// @param[out] out       the weights; left untouched on failure
// @return ok, or retargetTake()'s error
Status solveTakeWeights(const RetargetSetup& setup, const Project& project, const Take& take,
                        const std::string& take_file, TakeWeights& out, const Progress& progress = {}, int threads = 0);

} // namespace engine
