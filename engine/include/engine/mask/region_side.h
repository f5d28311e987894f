#pragma once
// Which side of the face a region is on, from its name (for the Left/Right variants of ARKit names).
#include <string>

namespace engine {

enum class FaceSide { none, left, right };

// The side a region name says: its words are split at non-alphanumeric characters and at lower-to-upper case
// changes ("left_upper" -> left, upper; "browL" -> brow, L; "UpperRight" -> Upper, Right) and compared without case.
// A word "left" or "l" means left, "right" or "r" means right; a name with both, or neither, has no side.
// "left" is the performer's left, as in ARKit's eyeBlinkLeft and the markers' _L suffix.
FaceSide regionSide(const std::string& region_name);

} // namespace engine
