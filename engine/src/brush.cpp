#include "engine/paint/brush.h"

#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

namespace engine {

namespace {

std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", static_cast<double>(value));
  return text;
}

// NaN fails every comparison, so `inRange` also rejects it.
bool inRange(float value, float lo, float hi) {
  return value >= lo && value <= hi;
}

} // namespace

Status Brush::validate(int region_count) const {
  assert(region_count >= 1 && "a mask has at least one region");
  if (mode != BrushMode::kPaint && mode != BrushMode::kErase && mode != BrushMode::kSmooth && mode != BrushMode::kFill)
    return Status::failure("", "brush mode " + std::to_string(static_cast<int>(mode)) + " is not a BrushMode");
  if (mode != BrushMode::kSmooth && (region < 0 || region >= region_count))
    return Status::failure("", "brush region " + std::to_string(region) + " is outside [0, " +
                                   std::to_string(region_count) + ") for a mask with " + std::to_string(region_count) +
                                   " regions");
  if (!(radius > 0.0f && radius <= 1.0f))
    return Status::failure("", "brush radius " + number(radius) + " is outside (0, 1] (UV units)");
  if (!inRange(strength, 0.0f, 1.0f))
    return Status::failure("", "brush strength " + number(strength) + " is outside [0, 1]");
  if (!inRange(hardness, 0.0f, 1.0f))
    return Status::failure("", "brush hardness " + number(hardness) + " is outside [0, 1]");
  if (!inRange(spacing, 0.01f, 10.0f))
    return Status::failure("", "brush spacing " + number(spacing) + " is outside [0.01, 10] (fraction of the radius)");
  if (!inRange(fill_tolerance, 0.0f, 1.0f))
    return Status::failure("", "brush fill_tolerance " + number(fill_tolerance) + " is outside [0, 1]");
  return Status::success();
}

} // namespace engine
