#pragma once
// The studio's look: a dark theme and the UI font, scaled for HiDPI.

namespace studio {

// Dark theme with blue accents; sizes scaled by `scale` (the window's content scale, >= 1 on HiDPI).
void applyTheme(float scale);

// Adds the UI font to ImGui's atlas: DejaVu Sans when installed, else ImGui's built-in font, at 15 px * scale.
// Call before the atlas is built (before the renderer backend's first NewFrame).
void loadFonts(float scale);

} // namespace studio
