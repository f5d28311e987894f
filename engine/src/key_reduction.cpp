#include "engine/export/key_reduction.h"

#include <algorithm>
#include <cassert>
#include <cfloat>
#include <cmath>

namespace engine {
namespace {

// The interpolation the guarantee is stated for: the straight line from key a to key b, evaluated at j.
double lerpAt(const std::vector<double>& y, int a, int b, int j) {
  const double t = static_cast<double>(j - a) / static_cast<double>(b - a);
  return y[static_cast<size_t>(a)] + (y[static_cast<size_t>(b)] - y[static_cast<size_t>(a)]) * t;
}

// True when every sample strictly between a and b is within the tolerance of the line a-b, with a margin of a few
// ulps so that another evaluation order (y_a (1 - t) + y_b t, ...) cannot push a sample over it.
bool segmentFits(const std::vector<double>& y, int a, int b, double tolerance) {
  for (int j = a + 1; j < b; ++j) {
    const double yj = y[static_cast<size_t>(j)];
    const double error = std::abs(lerpAt(y, a, b, j) - yj);
    if (tolerance == 0.0) {
      if (error != 0.0) return false;
      continue;
    }
    const double scale =
        std::max({std::abs(y[static_cast<size_t>(a)]), std::abs(y[static_cast<size_t>(b)]), std::abs(yj), tolerance});
    const double margin = 1e-9 * tolerance + 16.0 * DBL_EPSILON * scale;
    if (error > tolerance - margin) return false;
  }
  return true;
}

} // namespace

std::vector<int> reduceKeys(const std::vector<double>& values, double tolerance) {
  assert(tolerance >= 0.0 && "tolerance must be >= 0");
  const int n = static_cast<int>(values.size());
  std::vector<int> kept;
  if (n == 0) return kept;
  kept.push_back(0);
  int a = 0;
  while (a < n - 1) {
    // Grow the cone of slopes from key a that pass within the tolerance of every sample seen so far; every end b
    // whose own slope lies inside the cone is a candidate. Once the cone is empty no later end can fit.
    double lo = -INFINITY, hi = INFINITY;
    int best = a + 1;
    const double ya = values[static_cast<size_t>(a)];
    for (int b = a + 1; b < n; ++b) {
      const double dx = static_cast<double>(b - a);
      const double slope = (values[static_cast<size_t>(b)] - ya) / dx;
      if (slope >= lo && slope <= hi) best = b;
      lo = std::max(lo, (values[static_cast<size_t>(b)] - tolerance - ya) / dx);
      hi = std::min(hi, (values[static_cast<size_t>(b)] + tolerance - ya) / dx);
      if (lo > hi) break;
    }
    // The cone works with rounded slopes: confirm the candidate directly and back off until it fits (b = a + 1
    // always does, it has no sample in between).
    while (best > a + 1 && !segmentFits(values, a, best, tolerance))
      --best;
    kept.push_back(best);
    a = best;
  }
  return kept;
}

} // namespace engine
