#include "panels/timeline_layout.h"

#include <algorithm>
#include <cmath>

namespace studio {

ScrubBarLayout scrubBarLayout(float top, float height, float line_height) {
  ScrubBarLayout layout;
  const float bottom = top + height;
  if (height < 3.0f * line_height + 12.0f) {
    layout.legend = layout.labels = {top, top};
    layout.curves = {top, bottom};
    return layout;
  }
  layout.legend = {top, top + line_height + 4.0f};
  layout.labels = {bottom - line_height - 2.0f, bottom};
  layout.curves = {layout.legend.bottom, layout.labels.top};
  return layout;
}

std::vector<Tick> frameTicks(int frames, double rate, float left, float width, float label_width) {
  std::vector<Tick> ticks;
  if (frames < 2 || !(rate > 0.0) || !(width > 0.0f)) return ticks;
  const float pixels_per_frame = width / static_cast<float>(frames - 1);
  constexpr double kSeconds[] = {1, 2, 5, 10, 15, 30, 60, 120, 300, 600};
  constexpr float kGap = 8.0f;
  double seconds = kSeconds[std::size(kSeconds) - 1];
  for (const double s : kSeconds)
    if (static_cast<float>(s * rate) * pixels_per_frame >= label_width + kGap) {
      seconds = s;
      break;
    }
  const int step = std::max(1, static_cast<int>(std::lround(seconds * rate)));
  for (int f = 0; f < frames; f += step) {
    const float x = left + static_cast<float>(f) * pixels_per_frame;
    ticks.push_back({f, x, x + 3.0f + label_width <= left + width});
  }
  return ticks;
}

} // namespace studio
