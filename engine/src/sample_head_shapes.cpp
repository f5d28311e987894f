// The sample head's blendshapes, as deltas from the neutral. Each shape is a sum of smooth, compactly supported
// fields (exactly zero outside their support, so that the rigid head markers never move), or a re-evaluation of
// the skin with other eyelid openings, or a turn of the jaw about its hinge.
#include <cassert>

#include "sample_head_build.h"

namespace engine::sample {
namespace {

using Eigen::Vector3d;

// Weight of a ball of the given radius around `centre`: 1 at the centre, 0 from the radius on.
double ball(const Vector3d& p, const Vector3d& centre, double radius) {
  return bump((p - centre).squaredNorm() / (radius * radius));
}

double ellipsoidWeight(const Vector3d& p, const Vector3d& centre, const Vector3d& radii) {
  return bump((p - centre).cwiseQuotient(radii).squaredNorm());
}

// The part of `direction` tangent to the surface with unit normal n: skin slides over the skull.
Vector3d tangent(const Vector3d& n, const Vector3d& direction) {
  return direction - direction.dot(n) * n;
}

Vector3d side(const Vector3d& p, double s) {
  return {s * p.x(), p.y(), p.z()};
}

// Everything the shape fields need to know about the neutral head.
struct ShapeContext {
  const SampleHeadBuild& build;
  const GridLayout& layout;
  double theta_mouth = 0.0;
  double phi_corner = 0.0;
  Vector3d mouth_centre, mouth_corner; // mouth_corner on the subject's left
  int nv = 0;

  explicit ShapeContext(const SampleHeadBuild& b) : build(b), layout(b.layout), nv(static_cast<int>(b.V.rows())) {
    theta_mouth = layout.param.thetaAt(layout.ringT(layout.mouth_ring));
    phi_corner = layout.param.phiAt(layout.columnS(layout.mouth_corner_hi));
    mouth_centre = b.V.row(layout.mouth_ring * layout.columns + layout.columns / 2).transpose();
    mouth_corner = b.V.row(layout.mouth_ring * layout.columns + layout.mouth_corner_hi).transpose();
  }
  bool skin(int v) const { return v < build.skin_vertex_count; }
  Vector3d p(int v) const { return build.V.row(v).transpose(); }
  Vector3d n(int v) const { return build.N.row(v).transpose(); }
  double phi(int v) const { return layout.param.phiAt(layout.columnS(build.grid[v].column)); }
  double theta(int v) const { return gridTheta(layout, build.grid[v]); }
  // +1 on the upper lip side of the mouth line, -1 on the lower, 0 on the mouth ring outside the slit.
  int lipSide(int v) const {
    const GridVertex& g = build.grid[v];
    if (g.ring == layout.mouth_ring) return g.slit == 1 ? g.side : 0;
    return g.ring > layout.mouth_ring ? 1 : -1;
  }
  // Lip weight: 1 on the lips near the midline, fading to exactly 0 at the mouth corners (so the field is
  // continuous everywhere except across the mouth slit) and away from the mouth ring.
  double lipWeight(int v, int wanted_side, double reach_radians) const {
    if (!skin(v) || lipSide(v) != wanted_side) return 0.0;
    const double a = std::abs(phi(v)) / phi_corner;
    const double vertical = (theta(v) - theta_mouth) / reach_radians;
    return bump(a * a) * bump(vertical * vertical);
  }
};

// [SECTION] The jaw

// The jaw's reach: it fades out down the neck between these heights (cm), and behind the ramus between these
// azimuths (degrees; the hinge is in front of the ear). Wide fades keep every skin triangle from turning over.
constexpr double kNeckLow = -15.5, kNeckHigh = -11.0;
constexpr double kRamusFront = 76.0, kRamusBack = 105.0;

// How much a vertex follows the mandible: 1 on the lower lip, chin and jaw, 0 on the upper face, the neck and the
// back of the head, with a hard split only across the mouth slit.
double jawWeight(const ShapeContext& c, int v) {
  const SampleHeadBuild& b = c.build;
  if (v >= b.mouth_vertex_begin && v < b.mouth_vertex_end) {
    // The bag's floor turns with the jaw, its roof stays with the skull (its first vertex, the front pole, is
    // at the height of its centre).
    const double y = b.V(v, 1), y_centre = b.V(b.mouth_vertex_begin, 1);
    return 1.0 - smoothStep(y_centre - 0.8, y_centre + 0.6, y);
  }
  if (!c.skin(v)) return 0.0;
  const GridVertex& g = b.grid[v];
  if (g.ring >= c.layout.rings) return 0.0;
  const double a = std::abs(c.phi(v));
  const double ring_step = c.layout.param.thetaAt(c.layout.ringT(c.layout.mouth_ring + 1)) - c.theta_mouth;
  // A slit copy counts as lying a little above (upper lip) or below (lower lip) the mouth line.
  const double theta = c.theta(v) + (g.slit == 1 ? 0.75 * ring_step * g.side : 0.0);
  // The boundary runs along the mouth line, then from the corner up toward the jaw hinge in front of the ear.
  // It is sharp between the lips and widens toward the corners and over the cheek, where the skin stretches.
  const double beyond = std::max(0.0, a - c.phi_corner);
  const double boundary = c.theta_mouth + 0.36 * beyond;
  const double band = ring_step * (0.7 + 2.3 * smoothStep(0.45 * c.phi_corner, c.phi_corner, a)) + 0.35 * beyond;
  double w = smoothStep(-band, band, boundary - theta);
  // The neck stays: the skin under the jaw stretches down the neck.
  w *= smoothStep(kNeckLow, kNeckHigh, b.V(v, 1));
  // Nothing behind the jaw's ramus moves (the hinge is in front of the ear).
  w *= 1.0 - smoothStep(kRamusFront * kDegree, kRamusBack * kDegree, a);
  return w;
}

RowsX3d jawOpen(const ShapeContext& c, double degrees) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.nv; ++v) {
    const double w = jawWeight(c, v);
    if (w <= 0.0) continue; // exactly unmoved
    const double angle = w * degrees * kDegree;
    const Vector3d q = c.p(v) - kJawHinge;
    // Turn about the X axis: the chin goes down and back.
    const Vector3d r(q.x(), q.y() * std::cos(angle) - q.z() * std::sin(angle),
                     q.y() * std::sin(angle) + q.z() * std::cos(angle));
    d.row(v) = (r - q).transpose();
  }
  return d;
}

RowsX3d jawLeft(const ShapeContext& c, double shift) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.nv; ++v) {
    const double w = jawWeight(c, v);
    if (w > 0.0) d(v, 0) = w * shift;
  }
  return d;
}

// [SECTION] Mouth

RowsX3d smile(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    Vector3d delta = Vector3d::Zero();
    for (double s : {1.0, -1.0}) {
      // Corners up, out and back; the cheek rises and bunches under the eye.
      delta += 0.6 * ball(p, side(c.mouth_corner, s), 2.7) * Vector3d(s * 0.55, 0.75, -0.3);
      const double cheek = ball(p, {s * 3.6, -2.6, 6.3}, 2.8);
      delta += cheek * (0.3 * tangent(n, Vector3d(0.0, 1.0, 0.0)) + 0.15 * n);
      // The skin over the cheekbone bunches toward the zygomatic muscles' origin.
      delta += 0.2 * ball(p, {s * 4.8, -2.2, 6.0}, 2.6) * tangent(n, Vector3d(s * 0.3, 1.0, -0.3));
      delta += 0.08 * ball(p, side(kEyeCentreL, s) + Vector3d(0.0, -1.0, 1.0), 1.1) * Vector3d(0.0, 1.0, 0.0);
    }
    d.row(v) = delta.transpose();
  }
  return d;
}

RowsX3d mouthFrown(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    Vector3d delta = Vector3d::Zero();
    for (double s : {1.0, -1.0})
      delta += 0.45 * ball(p, side(c.mouth_corner, s), 2.4) * Vector3d(s * 0.25, -1.0, 0.0);
    // The chin boss pushes the lower lip up.
    delta += 0.15 * ball(p, {0.0, -9.2, 8.0}, 2.0) * tangent(n, Vector3d(0.0, 1.0, 0.0));
    d.row(v) = delta.transpose();
  }
  return d;
}

RowsX3d mouthStretch(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v);
    Vector3d delta = Vector3d::Zero();
    // The corners pull out, a little down and back; the lips move as a body (no sliding along their bumps).
    for (double s : {1.0, -1.0})
      delta += 0.5 * ball(p, side(c.mouth_corner, s), 2.6) * Vector3d(s, -0.3, -0.3);
    d.row(v) = delta.transpose();
  }
  return d;
}

RowsX3d upperLipRaise(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  const double reach = 9.0 * kDegree; // up past the nose base
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const double w = c.lipWeight(v, 1, reach);
    if (w > 0.0) d.row(v) = (0.35 * w * Vector3d(0.0, 1.0, 0.15)).transpose();
  }
  return d;
}

RowsX3d pucker(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v);
    // The lips push forward and gather toward the midline.
    const double w = ellipsoidWeight(p, c.mouth_centre + Vector3d(0.0, 0.0, -1.0), {3.8, 2.6, 3.2});
    Vector3d delta = w * Vector3d(-0.3 * p.x(), 0.0, 0.45);
    const double lips = std::max(c.lipWeight(v, 1, 5.0 * kDegree), c.lipWeight(v, -1, 5.0 * kDegree));
    delta += lips * Vector3d(0.0, 0.0, 0.3);
    for (double s : {1.0, -1.0})
      delta += ball(p, side(c.mouth_corner, s), 1.6) * Vector3d(-s * 0.35, 0.0, 0.2);
    d.row(v) = delta.transpose();
  }
  return d;
}

RowsX3d lipsFunnel(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v);
    const double w = ellipsoidWeight(p, c.mouth_centre + Vector3d(0.0, 0.0, -1.0), {3.6, 2.6, 3.2});
    Vector3d delta = w * Vector3d(-0.15 * p.x(), 0.0, 0.4);
    // The lips flare open into a funnel: the upper lip up, the lower lip down.
    delta += c.lipWeight(v, 1, 5.0 * kDegree) * Vector3d(0.0, 0.22, 0.15);
    delta += c.lipWeight(v, -1, 6.0 * kDegree) * Vector3d(0.0, -0.28, 0.15);
    for (double s : {1.0, -1.0})
      delta += ball(p, side(c.mouth_corner, s), 1.5) * Vector3d(-s * 0.3, 0.0, 0.1);
    d.row(v) = delta.transpose();
  }
  return d;
}

// [SECTION] Cheeks and nose

RowsX3d cheekPuff(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v);
    double w = 0.0;
    for (double s : {1.0, -1.0})
      w += ball(p, {s * 4.3, -5.2, 5.0}, 3.3);
    d.row(v) = (0.7 * w * c.n(v)).transpose();
  }
  return d;
}

RowsX3d noseWrinkle(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    Vector3d delta = Vector3d::Zero();
    for (double s : {1.0, -1.0}) {
      // The nose wings and the sides of the nose rise; the skin beside the bridge bunches up toward the inner
      // corners of the eyes.
      delta += 0.3 * ball(p, {s * 1.35, -3.1, 8.3}, 1.7) * tangent(n, Vector3d(0.0, 1.0, 0.0));
      delta += 0.25 * ball(p, {s * 1.6, 0.6, 7.3}, 1.6) * tangent(n, Vector3d(-s * 0.4, 0.6, 0.0));
    }
    // The skin on the bridge bunches and the tip lifts a little; so does the middle of the upper lip.
    delta += ball(p, {0.0, 0.6, 8.4}, 1.5) * (0.1 * tangent(n, Vector3d(0.0, -1.0, 0.0)) + 0.06 * n);
    delta += 0.1 * ball(p, {0.0, -3.0, 9.8}, 1.3) * Vector3d(0.0, 1.0, 0.0);
    delta += 0.1 * ball(p, {0.0, -5.3, 9.0}, 1.5) * Vector3d(0.0, 1.0, 0.0);
    d.row(v) = delta.transpose();
  }
  return d;
}

// [SECTION] Eyes and brows

// The skin with both eyes' lids at other openings (fractions of the neutral opening, see LidState), minus the
// neutral.
RowsX3d lids(const ShapeContext& c, double upper, double lower) {
  const LidState state{upper, lower}, rest{};
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  // Only the lid rows and the fissure margins change; re-evaluate those (the -X side is mirrored later).
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const GridVertex& g = c.build.grid[v];
    if (g.ring >= c.layout.rings || c.build.V(v, 0) < 0.0) continue;
    const bool margin = g.slit == 2 || g.slit == 3;
    if (!margin && warpedTheta(c.layout, g, state, state) == warpedTheta(c.layout, g, rest, rest)) continue;
    d.row(v) = (skinPoint(c.layout, g, state, state) - c.p(v)).transpose();
  }
  return d;
}

// The lids meet a third of the way up the fissure: the upper lid comes down over the eye, the lower rises a bit.
RowsX3d blink(const ShapeContext& c) {
  return lids(c, -0.35, 0.35);
}

RowsX3d eyeSquint(const ShapeContext& c) {
  RowsX3d d = lids(c, 0.8, 0.25);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    for (double s : {1.0, -1.0}) {
      const double w = ball(p, side(kEyeCentreL, s) + Vector3d(s * 0.3, -1.7, 0.7), 2.2);
      d.row(v) += (w * (0.2 * tangent(n, Vector3d(0.0, 1.0, 0.0)) + 0.05 * n)).transpose();
    }
  }
  return d;
}

RowsX3d eyeWide(const ShapeContext& c) {
  return lids(c, 1.45, 1.1);
}

RowsX3d browRaise(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    Vector3d delta = Vector3d::Zero();
    for (double s : {1.0, -1.0})
      delta += 0.6 * ellipsoidWeight(p, {s * 2.8, 3.1, 7.2}, {3.0, 3.0, 3.0}) * tangent(n, Vector3d(0.0, 1.0, 0.0));
    d.row(v) = delta.transpose();
  }
  return d;
}

RowsX3d browFrown(const ShapeContext& c) {
  RowsX3d d = RowsX3d::Zero(c.nv, 3);
  for (int v = 0; v < c.build.skin_vertex_count; ++v) {
    const Vector3d p = c.p(v), n = c.n(v);
    Vector3d delta = Vector3d::Zero();
    // The inner brows come down and together; the skin between them bunches forward.
    for (double s : {1.0, -1.0})
      delta += ball(p, {s * 1.9, 2.6, 7.8}, 2.0) * tangent(n, Vector3d(-s * 0.3, -0.35, 0.0));
    delta += ball(p, {0.0, 1.5, 8.2}, 1.6) * (0.08 * n + 0.08 * tangent(n, Vector3d(0.0, -1.0, 0.0)));
    d.row(v) = delta.transpose();
  }
  return d;
}

} // namespace

SampleShapeDeltas buildSampleHeadShapes(const SampleHeadBuild& build, const SampleHeadOptions& options) {
  assert(options.jaw_open_degrees > 0.0 && options.jaw_open_degrees <= 30.0 && "jaw_open_degrees in (0, 30]");
  assert(options.jaw_side_cm > 0.0 && options.jaw_side_cm <= 3.0 && "jaw_side_cm in (0, 3]");
  const ShapeContext c(build);
  SampleShapeDeltas out;
  auto add = [&](const char* name, RowsX3d delta) {
    out.names.emplace_back(name);
    out.deltas.push_back(std::move(delta));
  };
  add("jawOpen", jawOpen(c, options.jaw_open_degrees));
  add("smile", smile(c));
  add("mouthFrown", mouthFrown(c));
  add("mouthStretch", mouthStretch(c));
  add("upperLipRaise", upperLipRaise(c));
  add("pucker", pucker(c));
  add("lipsFunnel", lipsFunnel(c));
  add("cheekPuff", cheekPuff(c));
  add("noseWrinkle", noseWrinkle(c));
  add("blink", blink(c));
  add("eyeSquint", eyeSquint(c));
  add("eyeWide", eyeWide(c));
  add("browRaise", browRaise(c));
  add("browFrown", browFrown(c));
  // The fields above are symmetric in exact arithmetic; make them symmetric in floating point too.
  for (RowsX3d& delta : out.deltas)
    symmetrise(build, delta);
  out.symmetric_count = static_cast<int>(out.deltas.size());
  // Asymmetric extras: jawRight is jawLeft's mirror image.
  RowsX3d left = jawLeft(c, options.jaw_side_cm);
  RowsX3d right(left.rows(), 3);
  for (int v = 0; v < c.nv; ++v) {
    const int m = build.mirror[v];
    right.row(v) = left.row(m);
    right(v, 0) = -left(m, 0);
  }
  add("jawLeft", std::move(left));
  add("jawRight", std::move(right));
  return out;
}

} // namespace engine::sample
