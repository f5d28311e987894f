#pragma once
// Private to the sample head: the analytic skin surface and the grid the sample mesh samples it with.
//
// Frame: centimetres, Y up, the face looks toward +Z, the subject's left is +X (the AnimFace/ICT convention).
// The skin is star-shaped around kRayCentre: a point of the skin is found by casting the ray of elevation `theta`
// (radians, up positive) and azimuth `phi` (radians, 0 = +Z, +pi/2 = +X = subject's left) from kRayCentre to
// the zero level of a smooth signed distance field (cranium, face, jaw, chin, neck, nose, brows, cheekbones, ears,
// eye sockets with eyelid shells), then adding a radial displacement in (theta, phi) for features that must line
// up with the grid rows (lips around the mouth line, philtrum, mouth corners).
//
// Grid: ring i (0 = neck cut) and column j (0 = back of the head, columns/2 = front midline). Rings are cones of
// constant elevation (except the neck rings, which bend so that the neck is cut by the plane y = kNeckCutY), so
// the mouth and the eye fissures are slits along one ring: the slit vertices are duplicated (upper and lower
// copy). The eyes are opened by warping the elevation of the rows next to the eye slit (`LidState`); the mouth is
// closed at rest (both copies coincide) and opens when the jaw turns.
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace engine::sample {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;

// Landmarks of the analytic head, centimetres.
inline const Eigen::Vector3d kRayCentre{0.0, -0.5, -0.5};
inline constexpr double kNeckCutY = -17.0;                 // the neck stub ends in this plane
inline const Eigen::Vector3d kEyeCentreL{3.15, 0.7, 5.55}; // left eyeball centre (right = mirrored)
inline constexpr double kEyeRadius = 1.2;                  // eyeball radius
inline constexpr double kLidShellRadius = 1.38;            // the lids wrap the eyeball on this sphere
inline constexpr double kLidTuck = 0.04;                   // the lid margin tucks this far into the eyeball
inline const Eigen::Vector3d kJawHinge{0.0, -1.2, -1.6};   // jaw hinge axis: parallel to X through this point

// Elevation / azimuth parametrisation of the grid. Rings and columns are denser on the face.
struct Parametrisation {
  // Monotone map between the grid coordinate t in [0, 1] and the elevation theta in [theta_low, pi/2].
  std::vector<double> theta_table; // theta at equally spaced t samples
  std::vector<double> t_table;     // t at equally spaced theta samples
  double theta_low = 0.0;          // elevation of t = 0 before the neck bend
  double theta_high = kPi / 2;
  // Monotone odd map between a = 2 s - 1 in [0, 1] and |phi| in [0, pi].
  std::vector<double> phi_table; // |phi| at equally spaced a samples

  double thetaAt(double t) const; // t in [0, 1] -> theta
  double tAt(double theta) const; // theta in [theta_low, pi/2] -> t
  double phiAt(double s) const;   // s in [0, 1] -> phi in [-pi, pi], phiAt(0.5) == 0, phiAt(1 - s) == -phiAt(s)
};

Parametrisation makeParametrisation();

// Opening of one eye fissure as fractions of the neutral opening (1, 1). The upper margin sits
// upper * lid_upper * profile_upper(phi) above the slit ring; a negative `upper` brings it down toward the neutral
// lower margin instead (upper * lid_lower * profile_lower(phi)), so that upper = -k, lower = k closes the eye
// exactly along the line k of the way down to the neutral lower margin. `lower` works the same way downward.
struct LidState {
  double upper = 1.0;
  double lower = 1.0;
};

// The grid layout: resolution, slit rings and columns, and the neutral eye opening.
struct GridLayout {
  int columns = 0; // positions per ring; column c has s = c / columns
  int rings = 0;   // rings 0..rings-1 below the crown pole
  Parametrisation param;
  // Mouth slit on ring mouth_ring, duplicated columns (mouth_corner_lo, mouth_corner_hi) exclusive.
  int mouth_ring = 0;
  int mouth_corner_lo = 0, mouth_corner_hi = 0;
  // Left eye slit on ring eye_ring, duplicated columns (eye_corner_lo, eye_corner_hi) exclusive; the right eye
  // uses the mirrored columns (columns - hi, columns - lo).
  int eye_ring = 0;
  int eye_corner_lo = 0, eye_corner_hi = 0;
  double lid_upper = 0.0;         // radians from the slit ring to the neutral upper lid margin (middle of the eye)
  double lid_lower = 0.0;         // radians from the slit ring to the neutral lower lid margin
  double lid_reach_upper = 0.0;   // radians above the slit that the upper lid warp reaches
  double lid_reach_lower = 0.0;   // radians below the slit that the lower lid warp reaches
  int nose_base_ring = 0;         // ring through the subnasale (front midline)
  std::vector<double> neck_theta; // per column: elevation whose ray meets the skin in the plane y = kNeckCutY

  double ringT(int ring) const { return static_cast<double>(ring) / rings; }
  double columnS(int column) const { return static_cast<double>(column) / columns; }
};

GridLayout makeGridLayout(int columns, int rings);

// Where one skin vertex sits in the grid.
struct GridVertex {
  int ring = 0;
  int column = 0;
  int side = 0; // on a slit: +1 upper copy, -1 lower copy; 0 elsewhere
  int slit = 0; // 0 none, 1 mouth, 2 left eye, 3 right eye (also set for the corner vertices, with side 0)
};

// The unwarped elevation of a grid vertex (rings bend near the neck cut so that ring 0 lies in y = kNeckCutY).
double gridTheta(const GridLayout& layout, const GridVertex& g);

// The elevation of a grid vertex after the lid warp for the given lid states (left, right).
double warpedTheta(const GridLayout& layout, const GridVertex& g, const LidState& left, const LidState& right);

// Position of a skin vertex for the given lid states (the neutral skin uses LidState{} for both eyes).
Eigen::Vector3d skinPoint(const GridLayout& layout, const GridVertex& g, const LidState& left, const LidState& right);

// The raw surface point along the ray (theta, phi), including the radial feature displacement.
Eigen::Vector3d surfacePoint(const GridLayout& layout, double theta, double phi);

// Signed distance (approximate, negative inside) of the head's base volume.
double headDistance(const Eigen::Vector3d& p);

// Unit ray direction for elevation theta and azimuth phi.
inline Eigen::Vector3d rayDirection(double theta, double phi) {
  return {std::sin(phi) * std::cos(theta), std::sin(theta), std::cos(phi) * std::cos(theta)};
}

// Smooth compactly supported bump: (1 - q^2)^3 for q^2 < 1, exactly 0 outside.
inline double bump(double q2) {
  return q2 >= 1.0 ? 0.0 : (1.0 - q2) * (1.0 - q2) * (1.0 - q2);
}

// Cubic smoothstep from 0 at x <= lo to 1 at x >= hi (exact 0 and 1 outside the band).
inline double smoothStep(double lo, double hi, double x) {
  if (x <= lo) return 0.0;
  if (x >= hi) return 1.0;
  const double u = (x - lo) / (hi - lo);
  return u * u * (3.0 - 2.0 * u);
}

} // namespace engine::sample
