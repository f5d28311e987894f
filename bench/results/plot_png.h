#pragma once
// A tiny line-chart renderer for the figures of docs/RESULTS.md: polylines and labels (stb_easy_font) on an RGB
// canvas, written as PNG (stb_image_write). Enough for curves over time and bar-like comparisons; no dependencies
// beyond Debian's libstb-dev.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace plot {

struct Colour {
  unsigned char r, g, b;
};

inline constexpr Colour kPalette[] = {{31, 119, 180},  {214, 39, 40}, {44, 160, 44},  {255, 127, 14},
                                      {148, 103, 189}, {140, 86, 75}, {23, 190, 207}, {127, 127, 127}};

class Canvas {
public:
  Canvas(int width, int height)
      : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height * 3, 255) {}

  int width() const { return width_; }
  int height() const { return height_; }
  void pixel(int x, int y, Colour c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    unsigned char* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
  // A line `thickness` pixels wide (Bresenham, thickened with a square brush).
  void line(double x0, double y0, double x1, double y1, Colour c, int thickness = 1);
  void rect(int x0, int y0, int x1, int y1, Colour c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        pixel(x, y, c);
  }
  // Text with stb_easy_font, scaled by an integer factor; returns the width in pixels.
  int text(int x, int y, const std::string& s, Colour c, int scale = 1);
  bool writePng(const std::string& path) const;

private:
  int width_, height_;
  std::vector<unsigned char> pixels_;
};

struct Series {
  std::string label;
  std::vector<double> y; // one value per x sample
  Colour colour;
};

// A chart of series over x = x0 + i * dx, with the y range [y_min, y_max], axes, ticks and a legend.
struct Chart {
  std::string title, x_label, y_label;
  double x0 = 0.0, dx = 1.0, y_min = 0.0, y_max = 1.0;
  std::vector<Series> series;
  void draw(Canvas& canvas, int left, int top, int width, int height) const;
};

} // namespace plot
