#pragma once
// StrokeSample: one input sample of a paint stroke, as the app produces it from the pointer. A stroke is plain data,
// std::vector<StrokeSample>, so recorded strokes replay headless (tests, the CLI) exactly as the studio painted them.
#include <Eigen/Core>

namespace engine {

struct StrokeSample {
  Eigen::Vector2f uv = Eigen::Vector2f::Zero(); // texture position, u right, v up; [0,1]^2 is the image, outside is
                                                // allowed (the dab is clipped)
  float pressure = 1.0f;                        // pen pressure in [0, 1]; scales the brush strength (1 for a mouse)
  float radius = 0.0f; // dab radius in UV units (> 0), or 0 to use Brush::radius; a circle in UV space
  double time = 0.0;   // seconds since the stroke began; recorded for replay, the painter does not use it
};

} // namespace engine
