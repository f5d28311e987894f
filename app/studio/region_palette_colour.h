#pragma once
// regionPaletteColour: the colour of a region in the default palette, as the views draw it.
#include <glm/glm.hpp>

namespace studio {

// Colour of region `index` in the default palette (distinct, readable on dark grey): engine::regionPaletteColour, the
// palette of the exported masks.json too. @param[in] index  >= 0 (the palette repeats)
glm::vec3 regionPaletteColour(int index);

} // namespace studio
