#include "region_palette_colour.h"

#include <array>

#include "engine/mask/region_palette.h"

namespace studio {

glm::vec3 regionPaletteColour(int index) {
  // One palette for the view and the exported masks.json: the engine's.
  const std::array<float, 3> colour = engine::regionPaletteColour(index);
  return {colour[0], colour[1], colour[2]};
}

} // namespace studio
