#pragma once
// Private: rasterizing the UV triangles of a mesh, texel by texel (texel centres, the uv_coverage.h convention), on
// all cores. Used by uvCoverage() and by the suggested masks' label rasterizer.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/mask/uv_coverage.h"
#include "engine/project/mesh.h"
#include "parallel_for.h"

namespace engine::detail {

// One edge's orientation test, set up with the endpoints in lexicographic order so that the edge (p1, p0) of a
// neighbouring triangle yields exactly the negated value: a point on a shared edge is never outside both.
struct EdgeFunction {
  double su, sv, du, dv, sign;
  EdgeFunction(const Eigen::Vector2f& p0, const Eigen::Vector2f& p1) {
    const bool swap = p1.x() < p0.x() || (p1.x() == p0.x() && p1.y() < p0.y());
    const Eigen::Vector2f& s = swap ? p1 : p0;
    const Eigen::Vector2f& e = swap ? p0 : p1;
    su = s.x();
    sv = s.y();
    du = double(e.x()) - s.x(); // exact: a difference of two floats fits a double
    dv = double(e.y()) - s.y();
    sign = swap ? -1.0 : 1.0;
  }
  double operator()(double u, double v) const { return sign * (du * (v - sv) - dv * (u - su)); }
};

// The inclusive point-in-triangle test, set up once per triangle (the rasterizer evaluates it per texel).
struct TriangleTest {
  EdgeFunction e0, e1, e2;
  int orientation; // +1 counter-clockwise, -1 clockwise, 0 degenerate (contains nothing)
  TriangleTest(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c)
      : e0(a, b), e1(b, c), e2(c, a) {
    const double area =
        (double(b.x()) - a.x()) * (double(c.y()) - a.y()) - (double(b.y()) - a.y()) * (double(c.x()) - a.x());
    orientation = area > 0.0 ? 1 : (area < 0.0 ? -1 : 0);
  }
  bool operator()(double u, double v) const {
    if (orientation > 0) return e0(u, v) >= 0.0 && e1(u, v) >= 0.0 && e2(u, v) >= 0.0;
    if (orientation < 0) return e0(u, v) <= 0.0 && e1(u, v) <= 0.0 && e2(u, v) <= 0.0;
    return false;
  }
};

// Calls visit(t, x, y, u, v) for every texel (x, y) whose centre (u, v) passes the exact TriangleTest of selected
// triangle t (faces[t], or every triangle when `faces` is empty). Each thread owns a band of rows and clips every
// triangle to it, so two calls running at once never get the same texel; a texel on an edge shared by two triangles
// is visited for both.
template <class Visit>
void forEachUvTexel(const Mesh& mesh, const std::vector<bool>& faces, int width, int height, const Visit& visit) {
  std::vector<int> selected;
  for (int t = 0; t < mesh.faceCount(); ++t)
    if (faces.empty() || faces[static_cast<size_t>(t)]) selected.push_back(t);

  // Each thread owns a band of rows and clips every triangle to it, so no two threads write the same texel.
  parallelFor(height, [&](int row_begin, int row_end, int) {
    for (const int t : selected) {
      const Eigen::Vector2f a = mesh.UV.row(mesh.FUV(t, 0)).transpose();
      const Eigen::Vector2f b = mesh.UV.row(mesh.FUV(t, 1)).transpose();
      const Eigen::Vector2f c = mesh.UV.row(mesh.FUV(t, 2)).transpose();
      const double u_min = std::min({a.x(), b.x(), c.x()}), u_max = std::max({a.x(), b.x(), c.x()});
      const double v_min = std::min({a.y(), b.y(), c.y()}), v_max = std::max({a.y(), b.y(), c.y()});
      // Texel x has centre u = (x + 0.5) / width, so candidates satisfy x in [u_min*W - 0.5, u_max*W - 0.5];
      // one texel of margin on each side absorbs rounding, the exact test below decides.
      const double x_lo = std::floor(u_min * width - 0.5) - 1, x_hi = std::ceil(u_max * width - 0.5) + 1;
      const double y_lo = std::floor((1.0 - v_max) * height - 0.5) - 1,
                   y_hi = std::ceil((1.0 - v_min) * height - 0.5) + 1;
      if (x_hi < 0 || x_lo >= width || y_hi < row_begin || y_lo >= row_end) continue;
      const int x0 = static_cast<int>(std::max(0.0, x_lo)), x1 = static_cast<int>(std::min<double>(width - 1, x_hi));
      const int y0 = static_cast<int>(std::max<double>(row_begin, y_lo));
      const int y1 = static_cast<int>(std::min<double>(row_end - 1, y_hi));
      const TriangleTest inside(a, b, c);
      if (inside.orientation == 0) continue;
      for (int y = y0; y <= y1; ++y) {
        const double v = texelCenterV(y, height);
        // Narrow the row to the span where all three edge functions are >= 0 (solved for u), widened by one texel
        // on each side: the exact test below still decides every texel, so rounding here cannot change the result.
        double span_lo = x0, span_hi = x1;
        for (const EdgeFunction* e : {&inside.e0, &inside.e1, &inside.e2}) {
          // orientation * e(u) = offset - slope * u must be >= 0.
          const double offset = inside.orientation * e->sign * (e->du * (v - e->sv) + e->dv * e->su);
          const double slope = inside.orientation * e->sign * e->dv;
          if (slope > 0.0)
            span_hi = std::min(span_hi, std::floor(offset / slope * width - 0.5) + 1);
          else if (slope < 0.0)
            span_lo = std::max(span_lo, std::ceil(offset / slope * width - 0.5) - 1);
          else if (offset < 0.0)
            span_hi = -1; // parallel to this row and outside it
        }
        if (span_lo > span_hi) continue;
        for (int x = static_cast<int>(span_lo); x <= static_cast<int>(span_hi); ++x) {
          const double u = texelCenterU(x, width);
          if (inside(u, v)) visit(t, x, y, u, v);
        }
      }
    }
  });
}

} // namespace engine::detail
