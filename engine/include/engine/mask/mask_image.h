#pragma once
// MaskImage: the artist-painted region masks as one float image with one plane per region. This is the CPU copy
// that painting edits and undo restores; the GL texture is only a cache of it. No Eigen, no I/O (PNG reading lives
// in mask_set.h).
//
// Layout: planar, data[(region * height + y) * width + x]; y counts rows from the TOP of the image (PNG order),
// while v counts up from the bottom, so texel (x, y) has the UV centre ((x + 0.5) / width, 1 - (y + 0.5) / height).
#include <cassert>
#include <cstddef>
#include <vector>

namespace engine {

class MaskImage {
public:
  int width = 0;   // texels per row (> 0 for a usable image)
  int height = 0;  // rows (> 0 for a usable image)
  int regions = 0; // planes, one per region (>= 1 for a usable image)
  // regions * height * width values, planar [region][y][x]; after normalize() each texel's values are in [0, 1]
  // and sum to 1 over the regions.
  std::vector<float> data;

  MaskImage() = default;
  // An image of the given size with every value set to `fill`.
  MaskImage(int width_in, int height_in, int regions_in, float fill = 0.0f)
      : width(width_in), height(height_in), regions(regions_in),
        data(static_cast<size_t>(width_in) * height_in * regions_in, fill) {
    assert(width_in >= 0 && height_in >= 0 && regions_in >= 0 && "sizes must be non-negative");
  }

  // Number of texels in one plane.
  size_t texelCount() const { return static_cast<size_t>(width) * height; }
  // Index of (region, x, y) in `data`.
  size_t index(int region, int x, int y) const {
    assert(region >= 0 && region < regions && x >= 0 && x < width && y >= 0 && y < height && "texel out of range");
    return (static_cast<size_t>(region) * height + y) * width + x;
  }
  // The value of `region` at texel (x, y), y from the top row.
  float& at(int region, int x, int y) { return data[index(region, x, y)]; }
  float at(int region, int x, int y) const { return data[index(region, x, y)]; }
  // Pointer to the first value of a region's plane (width * height values, row-major from the top row).
  float* plane(int region) { return data.data() + static_cast<size_t>(region) * texelCount(); }
  const float* plane(int region) const { return data.data() + static_cast<size_t>(region) * texelCount(); }

  // UV centre of texel column x: (x + 0.5) / width.
  float texelCenterU(int x) const { return (static_cast<float>(x) + 0.5f) / static_cast<float>(width); }
  // UV centre of texel row y (counted from the top): 1 - (y + 0.5) / height.
  float texelCenterV(int y) const { return 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height); }
  // The texel whose cell contains (u, v): x = floor(u * width), y = floor((1 - v) * height), clamped to the image.
  int texelX(float u) const { return clampIndex(static_cast<float>(width) * u, width); }
  int texelY(float v) const { return clampIndex(static_cast<float>(height) * (1.0f - v), height); }

  // Normalizes every texel so that its values sum to 1 over the regions; negative values count as 0.
  // A texel where every region is 0 gets equal shares 1 / regions.
  void normalize() {
    const size_t n = texelCount();
    for (size_t t = 0; t < n; ++t)
      normalizeTexel(t);
  }
  // Same as normalize(), restricted to the rectangle [x0, x1) x [y0, y1) (clamped to the image); painting uses it
  // to renormalize only what a stroke touched.
  void normalizeRect(int x0, int y0, int x1, int y1) {
    x0 = x0 < 0 ? 0 : x0;
    y0 = y0 < 0 ? 0 : y0;
    x1 = x1 > width ? width : x1;
    y1 = y1 > height ? height : y1;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        normalizeTexel(static_cast<size_t>(y) * width + x);
  }

private:
  static int clampIndex(float scaled, int size) {
    // Compare in float first so huge or NaN inputs cannot overflow the int conversion.
    if (!(scaled > 0.0f)) return 0;
    if (scaled >= static_cast<float>(size)) return size - 1;
    const int i = static_cast<int>(scaled);
    return i < size ? i : size - 1;
  }
  void normalizeTexel(size_t t) {
    const size_t n = texelCount();
    float sum = 0.0f;
    for (int k = 0; k < regions; ++k) {
      float& value = data[k * n + t];
      if (!(value > 0.0f)) value = 0.0f; // also clears NaN
      sum += value;
    }
    if (sum > 0.0f) {
      const float inv = 1.0f / sum;
      for (int k = 0; k < regions; ++k)
        data[k * n + t] *= inv;
    } else {
      const float share = 1.0f / static_cast<float>(regions);
      for (int k = 0; k < regions; ++k)
        data[k * n + t] = share;
    }
  }
};

} // namespace engine
