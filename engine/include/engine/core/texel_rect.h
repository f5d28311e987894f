#pragma once
// TexelRect: a half-open rectangle of mask texels, [x0, x1) x [y0, y1), y counted from the top row. Painting and
// undo report what they changed as a TexelRect so the GL texture is re-uploaded partially.

namespace engine {

struct TexelRect {
  int x0 = 0; // first column
  int y0 = 0; // first row (from the top)
  int x1 = 0; // one past the last column
  int y1 = 0; // one past the last row

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return empty() ? 0 : x1 - x0; }
  int height() const { return empty() ? 0 : y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }

  // Grows this rectangle to cover `other` as well; an empty rectangle is the identity.
  void unite(const TexelRect& other) {
    if (other.empty()) return;
    if (empty()) {
      *this = other;
      return;
    }
    x0 = other.x0 < x0 ? other.x0 : x0;
    y0 = other.y0 < y0 ? other.y0 : y0;
    x1 = other.x1 > x1 ? other.x1 : x1;
    y1 = other.y1 > y1 ? other.y1 : y1;
  }
};

} // namespace engine
