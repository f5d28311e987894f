#include "plot_png.h"

#include <cstdio>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>

namespace plot {

void Canvas::line(double x0, double y0, double x1, double y1, Colour c, int thickness) {
  const double length = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  const int steps = std::max(1, static_cast<int>(std::ceil(length)));
  const int half = thickness / 2;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))),
              y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -half; dy <= thickness - 1 - half; ++dy)
      for (int dx = -half; dx <= thickness - 1 - half; ++dx)
        pixel(x + dx, y + dy, c);
  }
}

int Canvas::text(int x, int y, const std::string& s, Colour c, int scale) {
  static char buffer[99999];
  const int quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof buffer);
  // each quad: 4 vertices of (x, y, z, colour) floats
  const float* v = reinterpret_cast<const float*>(buffer);
  for (int q = 0; q < quads; ++q) {
    const float* quad = v + q * 16;
    const int qx0 = static_cast<int>(quad[0]), qy0 = static_cast<int>(quad[1]);
    const int qx1 = static_cast<int>(quad[8]), qy1 = static_cast<int>(quad[9]);
    rect(x + qx0 * scale, y + qy0 * scale, x + qx1 * scale - 1, y + qy1 * scale - 1, c);
  }
  return stb_easy_font_width(const_cast<char*>(s.c_str())) * scale;
}

bool Canvas::writePng(const std::string& path) const {
  return stbi_write_png(path.c_str(), width_, height_, 3, pixels_.data(), width_ * 3) != 0;
}

void Chart::draw(Canvas& canvas, int left, int top, int width, int height) const {
  const Colour ink{40, 40, 40}, grid{225, 225, 225};
  const int plot_left = left + 60, plot_top = top + 46, plot_right = left + width - 10, plot_bottom = top + height - 40;
  canvas.text(left + 60, top + 6, title, ink, 2);
  // y grid and ticks: five intervals
  for (int i = 0; i <= 5; ++i) {
    const double value = y_min + (y_max - y_min) * i / 5.0;
    const int y = plot_bottom - static_cast<int>(std::lround((plot_bottom - plot_top) * i / 5.0));
    canvas.line(plot_left, y, plot_right, y, grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", value);
    canvas.text(left + 4, y - 4, label, ink);
  }
  const size_t samples = series.empty() ? 0 : series.front().y.size();
  const double x_span = samples > 1 ? dx * static_cast<double>(samples - 1) : 1.0;
  for (int i = 0; i <= 5; ++i) {
    const int x = plot_left + static_cast<int>(std::lround((plot_right - plot_left) * i / 5.0));
    char label[32];
    std::snprintf(label, sizeof label, "%.3g", x0 + x_span * i / 5.0);
    canvas.line(x, plot_bottom, x, plot_bottom + 4, ink);
    canvas.text(x - 8, plot_bottom + 8, label, ink);
  }
  canvas.line(plot_left, plot_top, plot_left, plot_bottom, ink);
  canvas.line(plot_left, plot_bottom, plot_right, plot_bottom, ink);
  canvas.text(plot_left + (plot_right - plot_left) / 2 - 40, plot_bottom + 22, x_label, ink);
  canvas.text(left + 4, plot_top - 16, y_label, ink);
  const auto to_x = [&](size_t j) {
    return plot_left + (plot_right - plot_left) * (samples > 1 ? static_cast<double>(j) / (samples - 1) : 0.0);
  };
  const auto to_y = [&](double v) {
    const double t = std::clamp((v - y_min) / (y_max - y_min), 0.0, 1.0);
    return plot_bottom - (plot_bottom - plot_top) * t;
  };
  for (const Series& s : series)
    for (size_t j = 1; j < s.y.size(); ++j)
      canvas.line(to_x(j - 1), to_y(s.y[j - 1]), to_x(j), to_y(s.y[j]), s.colour, 2);
  // legend, top right
  int y = plot_top + 4;
  for (const Series& s : series) {
    const int w = static_cast<int>(s.label.size()) * 6 + 30;
    canvas.rect(plot_right - w, y + 2, plot_right - w + 16, y + 5, s.colour);
    canvas.text(plot_right - w + 22, y, s.label, ink);
    y += 14;
  }
}

} // namespace plot
