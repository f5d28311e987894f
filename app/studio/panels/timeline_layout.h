#pragma once
// Where the scrub bar draws its parts: the legend in a band at the top, the weight curves in the middle and the
// frame numbers in a band at the bottom, so that no text sits on a curve; and which frames get a tick, spaced so
// that their numbers never overlap and none runs past the right edge. Plain geometry, so it is tested without a
// window.
#include <vector>

namespace studio {

// A horizontal band of the scrub bar, in screen pixels.
struct Band {
  float top = 0.0f, bottom = 0.0f;
  float height() const { return bottom - top; }
};

struct ScrubBarLayout {
  Band legend; // the curves' names (empty when the bar is too short for three bands)
  Band curves; // the weight curves and the tick lines
  Band labels; // the tick frame numbers (empty when the bar is too short)
};

// The bands of a scrub bar `height` pixels tall from `top`, for text `line_height` pixels tall. A bar shorter than
// three lines keeps all of it for the curves.
ScrubBarLayout scrubBarLayout(float top, float height, float line_height);

// A tick: a frame and where its number starts.
struct Tick {
  int frame = 0;
  float x = 0.0f;     // the tick line
  bool label = false; // whether its number is drawn (it fits before the right edge)
};

// Ticks every 1, 2, 5, 10, 15, 30, 60, 120, 300 or 600 seconds (the first spacing at which the numbers, each at most
// `label_width` pixels wide, leave a gap between them) across a take of `frames` frames at `rate` frames per second,
// drawn `width` pixels wide from `left`.
std::vector<Tick> frameTicks(int frames, double rate, float left, float width, float label_width);

} // namespace studio
