#include "sample_head_surface.h"

#include <algorithm>
#include <cassert>

namespace engine::sample {
namespace {

using Eigen::Vector3d;

// [SECTION] Signed distance primitives (after Inigo Quilez's formulas; approximate distances are good enough
// because the surface is found by bisection along each ray).

double ellipsoid(const Vector3d& p, const Vector3d& centre, const Vector3d& radii) {
  const Vector3d q = p - centre;
  const double k0 = q.cwiseQuotient(radii).norm();
  const double k1 = q.cwiseQuotient(radii.cwiseProduct(radii)).norm();
  if (k1 < 1e-12) return -radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

double sphere(const Vector3d& p, const Vector3d& centre, double radius) {
  return (p - centre).norm() - radius;
}

// A capsule whose radius changes linearly from ra at a to rb at b.
double roundCone(const Vector3d& p, const Vector3d& a, const Vector3d& b, double ra, double rb) {
  const Vector3d ab = b - a;
  const double h = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - a - h * ab).norm() - (ra + h * (rb - ra));
}

// Polynomial smooth minimum (union) with blend radius k.
double smoothUnion(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * h - k * h * (1.0 - h);
}

// Smooth subtraction of the volume with distance b from the volume with distance a.
double smoothSubtract(double a, double b, double k) {
  return -smoothUnion(-a, b, k);
}

Vector3d mirrored(const Vector3d& p) {
  return {-p.x(), p.y(), p.z()};
}

// [SECTION] The base volume

// One half of the paired features, evaluated for the subject's left; the caller passes |x|.
double pairedFeatures(double d, const Vector3d& p) {
  // Cheekbones (zygomatic arch front) and the cheek fat below them.
  d = smoothUnion(d, ellipsoid(p, {4.5, -0.9, 4.6}, {1.8, 1.15, 1.8}), 1.3);
  d = smoothUnion(d, ellipsoid(p, {3.2, -3.0, 5.5}, {1.5, 1.5, 1.3}), 1.6);
  // Jaw angle (gonion) so that the mandible reads under the cheek.
  d = smoothUnion(d, ellipsoid(p, {4.5, -7.3, -0.4}, {0.7, 1.5, 1.8}), 1.4);
  // Brow ridge above the orbit.
  d = smoothUnion(d, ellipsoid(p, {2.85, 2.5, 6.6}, {2.3, 0.8, 1.3}), 0.9);
  // Ear: a flattened disc attached behind the jaw hinge.
  d = smoothUnion(d, ellipsoid(p, {6.9, -0.4, -1.6}, {1.05, 2.8, 1.75}), 1.1);
  // Nose wing (ala).
  d = smoothUnion(d, ellipsoid(p, {1.2, -3.45, 8.3}, {0.8, 0.7, 0.9}), 0.7);
  return d;
}

double pairedCarvings(double d, const Vector3d& p) {
  // Eye socket: a shallow orbit, then the lid shell that wraps the eyeball.
  d = smoothSubtract(d, sphere(p, kEyeCentreL + Vector3d(0.0, -0.1, 0.35), 1.45), 1.1);
  d = smoothSubtract(d, ellipsoid(p, {2.3, 0.75, 7.7}, {1.0, 0.9, 0.8}), 0.6);
  d = smoothUnion(d, sphere(p, kEyeCentreL, kLidShellRadius), 0.9);
  // Nostril openings under the nose.
  d = smoothSubtract(d, ellipsoid(p, {0.58, -3.8, 8.75}, {0.26, 0.12, 0.4}), 0.15);
  // Ear hollow (concha).
  d = smoothSubtract(d, ellipsoid(p, {7.85, -0.6, -1.4}, {0.5, 1.2, 0.8}), 0.4);
  return d;
}

} // namespace

double headDistance(const Vector3d& p) {
  const Vector3d half{std::abs(p.x()), p.y(), p.z()};
  // Cranium, upper face, lower face (mandible) and chin.
  double d = ellipsoid(p, {0.0, 2.4, -1.5}, {7.3, 9.1, 9.6});
  d = smoothUnion(d, ellipsoid(p, {0.0, -1.4, 2.6}, {6.2, 6.2, 5.5}), 1.6);
  d = smoothUnion(d, ellipsoid(p, {0.0, -6.3, 2.4}, {4.75, 4.75, 5.8}), 1.8);
  d = smoothUnion(d, ellipsoid(p, {0.0, -9.4, 6.2}, {2.3, 1.7, 2.0}), 1.6);
  // Neck: a vertical capsule behind the jaw.
  const Vector3d neck_p{p.x() * (5.4 / 5.9), p.y(), p.z()}; // elliptic: 11.8 cm wide, 10.8 cm deep
  d = smoothUnion(d, roundCone(neck_p, {0.0, -40.0, -1.6}, {0.0, -4.0, -1.6}, 5.4, 5.4), 2.8);
  d = pairedFeatures(d, half);
  // Nose: a bridge from the nasion to the tip, and the tip's ball.
  d = smoothUnion(d, roundCone(p, {0.0, 1.2, 7.2}, {0.0, -2.6, 9.1}, 0.55, 0.95), 0.8);
  d = smoothUnion(d, ellipsoid(p, {0.0, -2.9, 9.25}, {0.85, 0.75, 0.8}), 0.4);
  d = smoothUnion(d, ellipsoid(p, {0.0, -2.9, 8.0}, {1.6, 1.1, 1.1}), 0.6);
  // Glabella between the brows.
  d = smoothUnion(d, ellipsoid(p, {0.0, 2.1, 7.4}, {1.1, 0.9, 0.9}), 0.8);
  d = pairedCarvings(d, half);
  return d;
}

namespace {

// Distance along the unit ray d from kRayCentre to the first exit from the base volume.
double rayHit(const Vector3d& d) {
  double r = 0.5;
  double prev = r;
  double value = headDistance(kRayCentre + r * d);
  assert(value < 0.0 && "the ray centre must be inside the head");
  // March outward with steps bounded by the (approximate) distance, then bisect the bracket.
  while (value < 0.0 && r < 60.0) {
    prev = r;
    r += std::max(0.01, 0.5 * -value);
    value = headDistance(kRayCentre + r * d);
  }
  double lo = prev, hi = r;
  for (int k = 0; k < 48; ++k) {
    const double mid = 0.5 * (lo + hi);
    (headDistance(kRayCentre + mid * d) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Table-driven monotone map x in [0, 1] -> y in [y0, y1] whose dy/dx is proportional to 1 / density(y).
std::vector<double> inverseCumulative(double y0, double y1, double (*density)(double), int samples) {
  const int fine = 16 * samples;
  std::vector<double> cumulative(fine + 1, 0.0);
  for (int k = 1; k <= fine; ++k) {
    const double ya = y0 + (y1 - y0) * (k - 1) / fine;
    const double yb = y0 + (y1 - y0) * k / fine;
    cumulative[k] = cumulative[k - 1] + 0.5 * (density(ya) + density(yb)) * (yb - ya);
  }
  const double total = cumulative[fine];
  std::vector<double> table(samples + 1);
  int k = 0;
  for (int i = 0; i <= samples; ++i) {
    const double target = total * i / samples;
    while (k < fine - 1 && cumulative[k + 1] < target)
      ++k;
    const double f = std::clamp((target - cumulative[k]) / (cumulative[k + 1] - cumulative[k]), 0.0, 1.0);
    table[i] = y0 + (y1 - y0) * (k + f) / fine;
  }
  table.front() = y0;
  table.back() = y1;
  return table;
}

// Rings per radian: dense on the face, denser still at the eyes and the mouth.
double ringDensity(double theta) {
  const double deg = theta / kDegree;
  const double face = smoothStep(-68.0, -58.0, deg) * (1.0 - smoothStep(48.0, 62.0, deg));
  const double eyes = smoothStep(-4.0, 2.0, deg) * (1.0 - smoothStep(14.0, 20.0, deg));
  const double mouth = smoothStep(-46.0, -41.0, deg) * (1.0 - smoothStep(-27.0, -22.0, deg));
  const double neck = 1.0 - smoothStep(-66.0, -58.0, deg);
  return 0.32 + 0.68 * face + 0.55 * eyes + 0.75 * mouth + 0.25 * neck;
}

// Columns per radian: dense on the face (|phi| < 75 degrees), sparse at the back.
double columnDensity(double phi) {
  const double deg = std::abs(phi) / kDegree;
  return 0.3 + 0.7 * (1.0 - smoothStep(95.0, 125.0, deg)) + 0.35 * (1.0 - smoothStep(25.0, 45.0, deg));
}

double interpolate(const std::vector<double>& table, double x) {
  const int n = static_cast<int>(table.size()) - 1;
  const double f = std::clamp(x, 0.0, 1.0) * n;
  const int k = std::min(static_cast<int>(f), n - 1);
  return table[k] + (table[k + 1] - table[k]) * (f - k);
}

constexpr int kTableSamples = 8192;
constexpr double kThetaLow = -72.0 * kDegree;

// Lid margin shape along the fissure: x in [-1, 1] from the inner to the outer corner.
double lidProfile(double x, double skew) {
  if (std::abs(x) >= 1.0) return 0.0;
  return (1.0 - x * x) * (1.0 + skew * x);
}

// The upper lid margin peaks a little toward the nose, the lower one dips a little toward the temple.
double upperProfile(double x) {
  return lidProfile(x, -0.22);
}
double lowerProfile(double x) {
  return lidProfile(x, 0.25);
}

// Radians from the slit ring up to the upper lid margin at x (see LidState).
double upperLidOffset(const GridLayout& layout, const LidState& lids, double x) {
  return lids.upper >= 0.0 ? lids.upper * layout.lid_upper * upperProfile(x)
                           : lids.upper * layout.lid_lower * lowerProfile(x);
}

// Radians from the slit ring down to the lower lid margin at x.
double lowerLidOffset(const GridLayout& layout, const LidState& lids, double x) {
  return lids.lower >= 0.0 ? lids.lower * layout.lid_lower * lowerProfile(x)
                           : lids.lower * layout.lid_upper * upperProfile(x);
}

// Radial offsets (cm) that must follow the grid rings: lips around the mouth ring, philtrum, mouth corners.
double radialFeatures(const GridLayout& layout, double theta, double phi) {
  const double theta_m = layout.param.thetaAt(layout.ringT(layout.mouth_ring));
  const double phi_c = layout.param.phiAt(layout.columnS(layout.mouth_corner_hi));
  const double a = std::abs(phi);
  if (a > 2.0 * phi_c) return 0.0;
  double offset = 0.0;
  // Lips: each lip is a bump beside the mouth ring, thinning toward the corners.
  const double lateral = std::cbrt(bump((a / (1.1 * phi_c)) * (a / (1.1 * phi_c))));
  const double bow = 1.0 + 0.18 * bump(((a - 0.32 * phi_c) / (0.3 * phi_c)) * ((a - 0.32 * phi_c) / (0.3 * phi_c)));
  const double upper_h = 4.6 * kDegree * bow * (0.55 + 0.45 * lateral);
  const double lower_h = 5.6 * kDegree * (0.55 + 0.45 * lateral);
  if (theta >= theta_m) {
    const double x = (theta - theta_m) / upper_h;
    const double q = (x - 0.5) / 0.5;
    offset += 0.42 * lateral * bump(q * q) * (1.0 + 0.25 * lateral);
    // Philtrum groove between the lip and the nose base.
    const double theta_nb = layout.param.thetaAt(layout.ringT(layout.nose_base_ring));
    const double along = (theta - 0.5 * (theta_m + upper_h + theta_nb)) / (0.5 * (theta_nb - theta_m - upper_h) + 1e-9);
    const double across = phi / (2.2 * kDegree);
    offset -= 0.07 * bump(along * along * 0.8 + across * across);
  } else {
    const double x = (theta_m - theta) / lower_h;
    const double q = (x - 0.45) / 0.55;
    offset += 0.5 * lateral * bump(q * q) * (1.0 + 0.25 * lateral);
  }
  // Mouth corners sink a little into the cheek.
  const double dt = (theta - theta_m) / (3.0 * kDegree);
  const double dp = (a - phi_c) / (3.0 * kDegree);
  offset -= 0.22 * bump(dt * dt + dp * dp);
  return offset;
}

} // namespace

// [SECTION] Parametrisation

double Parametrisation::thetaAt(double t) const {
  return interpolate(theta_table, t);
}

double Parametrisation::tAt(double theta) const {
  return interpolate(t_table, (theta - theta_low) / (theta_high - theta_low));
}

double Parametrisation::phiAt(double s) const {
  // Evaluate on the left half and mirror, so that the map is exactly odd about s = 0.5.
  if (s >= 0.5) return interpolate(phi_table, 2.0 * s - 1.0);
  return -interpolate(phi_table, 1.0 - 2.0 * s);
}

Parametrisation makeParametrisation() {
  Parametrisation p;
  p.theta_low = kThetaLow;
  p.theta_high = kPi / 2;
  p.theta_table = inverseCumulative(p.theta_low, p.theta_high, ringDensity, kTableSamples);
  // The inverse of theta_table on an even theta grid.
  p.t_table.resize(kTableSamples + 1);
  int k = 0;
  for (int i = 0; i <= kTableSamples; ++i) {
    const double theta = p.theta_low + (p.theta_high - p.theta_low) * i / kTableSamples;
    while (k < kTableSamples - 1 && p.theta_table[k + 1] < theta)
      ++k;
    const double f = std::clamp((theta - p.theta_table[k]) / (p.theta_table[k + 1] - p.theta_table[k]), 0.0, 1.0);
    p.t_table[i] = (k + f) / kTableSamples;
  }
  p.phi_table = inverseCumulative(0.0, kPi, columnDensity, kTableSamples);
  return p;
}

// [SECTION] Grid layout

GridLayout makeGridLayout(int columns, int rings) {
  assert(columns % 2 == 0 && columns >= 64 && "the sample head needs an even number of columns >= 64");
  assert(rings >= 48 && "the sample head needs at least 48 rings");
  GridLayout g;
  g.columns = columns;
  g.rings = rings;
  g.param = makeParametrisation();
  auto nearestRing = [&](double theta) { return static_cast<int>(std::lround(g.param.tAt(theta) * rings)); };
  auto nearestColumn = [&](double phi) {
    // phiAt is monotone: search the column whose azimuth is closest.
    int best = columns / 2;
    for (int c = columns / 2; c <= columns; ++c)
      if (std::abs(g.param.phiAt(g.columnS(c)) - phi) < std::abs(g.param.phiAt(g.columnS(best)) - phi)) best = c;
    return best;
  };
  auto elevation = [](const Vector3d& p) {
    const Vector3d q = p - kRayCentre;
    return std::atan2(q.y(), std::hypot(q.x(), q.z()));
  };
  auto azimuth = [](const Vector3d& p) {
    const Vector3d q = p - kRayCentre;
    return std::atan2(q.x(), q.z());
  };
  // Mouth line and corners.
  g.mouth_ring = nearestRing(elevation({0.0, -6.75, 8.8}));
  g.mouth_corner_hi = nearestColumn(azimuth({2.3, -6.9, 8.1}));
  g.mouth_corner_lo = columns - g.mouth_corner_hi;
  g.nose_base_ring = nearestRing(elevation({0.0, -4.2, 8.9}));
  // Eye fissure through the eyeball centre, as wide as the stretch of the eye ring that lies on the lid shell.
  g.eye_ring = nearestRing(elevation(kEyeCentreL));
  g.eye_corner_lo = g.eye_corner_hi = nearestColumn(azimuth(kEyeCentreL));
  auto onShell = [&](int c) {
    const Vector3d d = rayDirection(g.param.thetaAt(g.ringT(g.eye_ring)), g.param.phiAt(g.columnS(c)));
    return (kRayCentre + rayHit(d) * d - kEyeCentreL).norm() < kLidShellRadius + 0.3;
  };
  while (onShell(g.eye_corner_lo - 1))
    --g.eye_corner_lo;
  while (onShell(g.eye_corner_hi + 1))
    ++g.eye_corner_hi;
  assert(g.eye_corner_hi - g.eye_corner_lo >= 4 && "the eye fissure must span several columns");
  assert(g.mouth_corner_hi - g.mouth_corner_lo >= 4 && "the mouth slit must span several columns");
  const double eye_distance = (kEyeCentreL - kRayCentre).norm();
  g.lid_upper = 0.6 / eye_distance;
  g.lid_lower = 0.4 / eye_distance;
  // The warp must stay injective: d(theta')/d(theta) = 1 - 2 * opening / reach > 0 for the widest opening
  // (eyeWide opens the upper lid 1.45 times, the lower 1.1 times).
  g.lid_reach_upper = 3.4 * g.lid_upper;
  g.lid_reach_lower = 3.4 * g.lid_lower;
  // Neck rings bend so that ring 0 is the plane y = kNeckCutY: per column, bisect the elevation.
  g.neck_theta.assign(columns, 0.0);
  for (int c = columns / 2; c <= columns; ++c) {
    const double phi = g.param.phiAt(g.columnS(c));
    double lo = -89.0 * kDegree, hi = -45.0 * kDegree;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      const Vector3d d = rayDirection(mid, phi);
      const double y = kRayCentre.y() + rayHit(d) * d.y();
      (y < kNeckCutY ? lo : hi) = mid;
    }
    g.neck_theta[c % columns] = 0.5 * (lo + hi);
    g.neck_theta[(columns - c) % columns] = 0.5 * (lo + hi);
  }
  return g;
}

double gridTheta(const GridLayout& layout, const GridVertex& g) {
  if (g.ring >= layout.rings) return kPi / 2;
  const double t = layout.ringT(g.ring);
  const double theta = layout.param.thetaAt(t);
  // Below the chin the rings bend from their cone to the neck cut plane.
  const double t_bend = layout.param.tAt(-58.0 * kDegree);
  if (t >= t_bend) return theta;
  const double theta_bend = layout.param.thetaAt(t_bend);
  const double theta_cut = layout.neck_theta[g.column % layout.columns];
  return theta_cut +
         (theta - layout.param.theta_low) * (theta_bend - theta_cut) / (theta_bend - layout.param.theta_low);
}

double warpedTheta(const GridLayout& layout, const GridVertex& g, const LidState& left, const LidState& right) {
  const double theta = gridTheta(layout, g);
  // Which eye's columns is the vertex in (the right eye's columns mirror the left's)?
  int column = g.column;
  const LidState* lids = &left;
  if (column < layout.columns / 2) {
    column = layout.columns - column;
    lids = &right;
  }
  if (column <= layout.eye_corner_lo || column >= layout.eye_corner_hi) return theta;
  const double phi_lo = layout.param.phiAt(layout.columnS(layout.eye_corner_lo));
  const double phi_hi = layout.param.phiAt(layout.columnS(layout.eye_corner_hi));
  const double x = (layout.param.phiAt(layout.columnS(column)) - 0.5 * (phi_lo + phi_hi)) / (0.5 * (phi_hi - phi_lo));
  const double theta_slit = layout.param.thetaAt(layout.ringT(layout.eye_ring));
  const bool upper = g.ring > layout.eye_ring || (g.ring == layout.eye_ring && g.side > 0);
  const bool lower = g.ring < layout.eye_ring || (g.ring == layout.eye_ring && g.side < 0);
  if (upper) {
    const double reach = (theta - theta_slit) / layout.lid_reach_upper;
    if (reach >= 1.0) return theta;
    return theta + upperLidOffset(layout, *lids, x) * (1.0 - reach) * (1.0 - reach);
  }
  if (lower) {
    const double reach = (theta_slit - theta) / layout.lid_reach_lower;
    if (reach >= 1.0) return theta;
    return theta - lowerLidOffset(layout, *lids, x) * (1.0 - reach) * (1.0 - reach);
  }
  return theta;
}

Vector3d surfacePoint(const GridLayout& layout, double theta, double phi) {
  const Vector3d d = rayDirection(theta, phi);
  return kRayCentre + (rayHit(d) + radialFeatures(layout, theta, phi)) * d;
}

Vector3d skinPoint(const GridLayout& layout, const GridVertex& g, const LidState& left, const LidState& right) {
  const double theta = warpedTheta(layout, g, left, right);
  const double phi = layout.param.phiAt(layout.columnS(g.column));
  Vector3d p = surfacePoint(layout, theta, phi);
  if (g.slit == 2 || g.slit == 3) {
    // A lid margin open at least half way tucks into the eyeball so that no gap shows between lid and eye; a
    // closed one lies on the lid shell so that no eye shows between the lids.
    const LidState& lids = g.slit == 2 ? left : right;
    const double height = upperLidOffset(layout, lids, 0.0) + lowerLidOffset(layout, lids, 0.0);
    const double open = std::clamp(2.0 * height / (layout.lid_upper + layout.lid_lower), 0.0, 1.0);
    const Vector3d centre = g.slit == 2 ? kEyeCentreL : mirrored(kEyeCentreL);
    const Vector3d tucked = centre + (kEyeRadius - kLidTuck) * (p - centre).normalized();
    p += open * (tucked - p);
  }
  return p;
}

} // namespace engine::sample
