#include "engine/mask/region_palette.h"

namespace engine {

std::array<float, 3> regionPaletteColour(int index) {
  // Hand-picked hues that stay apart on a dark UI and on skin.
  static const std::array<float, 3> kPalette[] = {
      {0.95f, 0.42f, 0.26f}, {0.22f, 0.62f, 0.98f}, {0.36f, 0.85f, 0.42f}, {0.96f, 0.80f, 0.22f},
      {0.78f, 0.42f, 0.95f}, {0.20f, 0.88f, 0.86f}, {0.98f, 0.45f, 0.70f}, {0.62f, 0.78f, 0.30f},
  };
  const int n = static_cast<int>(sizeof(kPalette) / sizeof(kPalette[0]));
  const std::array<float, 3> base = kPalette[((index % n) + n) % n];
  // Later cycles get darker so that 16 regions stay distinguishable.
  const float scale = 1.0f - 0.25f * static_cast<float>((index / n) % 3);
  return {base[0] * scale, base[1] * scale, base[2] * scale};
}

} // namespace engine
