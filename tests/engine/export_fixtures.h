#pragma once
// Small solved takes built inline for the exporter tests: known weights, names and rates.
#include <cmath>
#include <string>
#include <vector>

#include "engine/solve/take_weights.h"

namespace test_support {

// #regions x #shapes smooth curves over `frames` frames (weights in [0, 1], some exactly 0 for a stretch), with
// names region0.. / shape0.. unless given.
inline engine::TakeWeights syntheticWeights(int frames, double rate, std::vector<std::string> regions,
                                            std::vector<std::string> shapes, int first_frame = 1) {
  engine::TakeWeights w;
  w.project_file = "/projects/face/project.json";
  w.take_file = "/projects/face/takes/take 1.c3d";
  w.rate = rate;
  w.first_frame = first_frame;
  w.region_names = std::move(regions);
  w.shape_names = std::move(shapes);
  w.mode = w.region_names.size() == 1 && w.region_names[0] == "global" ? engine::SolveMode::global
                                                                       : engine::SolveMode::localized;
  const int rows = w.regionCount() * w.shapeCount();
  w.W.resize(rows, frames);
  for (int r = 0; r < rows; ++r)
    for (int j = 0; j < frames; ++j) {
      double v = 0.5 + 0.5 * std::sin(0.05 * (r + 1) * j + r);
      if (r % 3 == 0 && j > frames / 4 && j < frames / 2) v = 0.0; // a silent stretch
      w.W(r, j) = v * (0.3 + 0.7 / (r + 1));
    }
  w.summary.frames = frames;
  w.summary.unsolved_frames = 2;
  w.summary.too_few_head_frames = 2;
  w.summary.unsolved_frame_indices = {3, 4};
  w.summary.mean_fit_rms = 0.125;
  return w;
}

} // namespace test_support
