#pragma once
// The default colours of regions (the studio's overlay palette), for exports that describe regions to other tools.
#include <array>

namespace engine {

// Linear RGB in [0, 1] of region `index`: eight hand-picked hues, darker on each later cycle of eight.
// The studio's regionPaletteColour() returns these.
std::array<float, 3> regionPaletteColour(int index);

} // namespace engine
