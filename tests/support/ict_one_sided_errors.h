#pragma once
// The error of Figure 2's solved face against the ground truth (ict_one_sided_project.h): every frame's localized
// blend of the solved weights compared with the split shapes that posed the performance, at every paintable vertex,
// in mm. Used by tests/engine/test_ict_suggested_masks.cpp and bench/results/figure2_results.cpp.
#include <algorithm>
#include <string>
#include <vector>

#include "engine/project/project.h"
#include "engine/solve/localized_blend.h"
#include "engine/solve/region_rig.h"
#include "engine/solve/retarget.h"
#include "engine/solve/take_weights.h"
#include "ict_one_sided_project.h"

namespace test_support {

struct FaceErrors {
  std::vector<double> mean_mm, max_mm; // per frame, over the paintable vertices
  engine::TakeWeights weights;

  // The mean of mean_mm over frames [first, last].
  double mean(int first, int last) const {
    double sum = 0.0;
    for (int f = first; f <= last; ++f)
      sum += mean_mm[static_cast<size_t>(f)];
    return sum / (last - first + 1);
  }
  double largest(int first, int last) const {
    return *std::max_element(max_mm.begin() + first, max_mm.begin() + last + 1);
  }
};

// Solves `project` (Figure 2's, possibly with other masks) in `mode` and measures the face against the truth.
// @return "" or what failed
inline std::string faceErrors(const engine::Project& project, engine::SolveMode mode, const IctOneSidedProject& fixture,
                              FaceErrors& out) {
  const engine::Rig& rig = fixture.rig;
  const int V = rig.vertexCount(), frames = static_cast<int>(fixture.performance_weights.cols());
  std::vector<bool> paintable(static_cast<size_t>(V), false);
  for (int f = 0; f < rig.neutral.faceCount(); ++f)
    if (rig.paintable_faces[static_cast<size_t>(f)])
      for (int c = 0; c < 3; ++c)
        paintable[static_cast<size_t>(rig.neutral.F(f, c))] = true;
  engine::TakeCache cache;
  engine::RetargetSetup setup;
  engine::RetargetOverrides overrides;
  overrides.mode = mode;
  engine::Status status = engine::prepareRetarget(project, overrides, cache, setup);
  const engine::Take* take = status ? cache.get(project.takes[0], status) : nullptr;
  if (take) status = engine::solveTakeWeights(setup, project, *take, project.takes[0].string(), out.weights);
  engine::RegionRig region_rig;
  if (status) status = engine::loadRegionRig(project, mode, region_rig);
  if (!status) return status.text();
  engine::LocalizedBlend blend(region_rig.rig, region_rig.region_weights, 1);
  engine::Mesh::RowsX3f face(V, 3);
  out.mean_mm.clear();
  out.max_mm.clear();
  for (int f = 0; f < frames; ++f) {
    engine::Mesh::RowsX3f truth = rig.neutral.V;
    for (int j = 0; j < fixture.halves.shapeCount(); ++j)
      truth +=
          static_cast<float>(fixture.performance_weights(j, f)) * fixture.halves.shapes[static_cast<size_t>(j)].delta;
    Eigen::MatrixXf w(out.weights.regionCount(), out.weights.shapeCount());
    for (int k = 0; k < out.weights.regionCount(); ++k)
      for (int i = 0; i < out.weights.shapeCount(); ++i)
        w(k, i) = static_cast<float>(out.weights.weight(k, i, f));
    blend.evaluate(w, face);
    double sum = 0.0, largest = 0.0;
    int count = 0;
    for (int v = 0; v < V; ++v) {
      if (!paintable[static_cast<size_t>(v)]) continue;
      const double e = 10.0 * (face.row(v) - truth.row(v)).norm(); // cm -> mm
      sum += e, ++count;
      largest = std::max(largest, e);
    }
    out.mean_mm.push_back(sum / count);
    out.max_mm.push_back(largest);
  }
  return "";
}

} // namespace test_support
