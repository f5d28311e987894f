// Builds the neutral sample head mesh: the skin grid with its slits, the eyeballs and the mouth bag.
#include <cassert>

#include "sample_head_build.h"

namespace engine::sample {
namespace {

using Eigen::Vector3d;

constexpr int kMaterialFace = 0;
constexpr int kMaterialEyes = 1;
constexpr int kMaterialMouth = 2;

// The mouth bag: an ellipsoid behind the lips, inside the skin.
const Vector3d kMouthBagCentre{0.0, -6.75, 5.3};
const Vector3d kMouthBagRadii{2.3, 1.35, 2.35};
constexpr int kMouthBagStacks = 10;
constexpr int kMouthBagSlices = 20;

// Growing lists of the mesh being built (converted to Eigen at the end).
struct MeshLists {
  std::vector<Vector3d> V;
  std::vector<Eigen::Vector2f> UV;
  std::vector<Eigen::Vector3i> F, FUV;
  std::vector<int> material;
  std::vector<int> mirror;

  void face(int a, int b, int c, int ta, int tb, int tc, int m) {
    F.emplace_back(a, b, c);
    FUV.emplace_back(ta, tb, tc);
    material.push_back(m);
  }
};

// A UV sphere about the +Z (gaze) axis: front pole, stacks - 1 rings of `slices` vertices, back pole.
// Direction (sin a sin b, sin a cos b, cos a): a = polar angle from +Z, b = angle from +Y toward +X, so that the
// mirror image of slice l is slice (slices - l) % slices. UVs form a latitude/longitude layout in [0, 1]^2,
// u = l / slices, v = k / stacks (front pole at v = 0), counter-clockwise like the faces.
int appendSphere(MeshLists& m, const Vector3d& centre, const Vector3d& radii, int stacks, int slices, int material) {
  const int first = static_cast<int>(m.V.size());
  auto point = [&](int k, int l) {
    const double a = kPi * k / stacks, b = 2.0 * kPi * l / slices;
    return Vector3d(centre.x() + radii.x() * std::sin(a) * std::sin(b),
                    centre.y() + radii.y() * std::sin(a) * std::cos(b), centre.z() + radii.z() * std::cos(a));
  };
  m.V.push_back(centre + Vector3d(0.0, 0.0, radii.z()));
  for (int k = 1; k < stacks; ++k)
    for (int l = 0; l < slices; ++l)
      m.V.push_back(point(k, l));
  m.V.push_back(centre - Vector3d(0.0, 0.0, radii.z()));
  const int back = first + 1 + (stacks - 1) * slices;
  auto vertex = [&](int k, int l) { return first + 1 + (k - 1) * slices + l % slices; };
  // UVs: (slices + 1) per inner ring, plus one per pole triangle at each pole.
  const int uv_first = static_cast<int>(m.UV.size());
  for (int k = 1; k < stacks; ++k)
    for (int l = 0; l <= slices; ++l)
      m.UV.emplace_back(static_cast<float>(l) / slices, static_cast<float>(k) / stacks);
  auto uv = [&](int k, int l) { return uv_first + (k - 1) * (slices + 1) + l; };
  const int uv_front = static_cast<int>(m.UV.size());
  for (int l = 0; l < slices; ++l)
    m.UV.emplace_back((l + 0.5f) / slices, 0.0f);
  const int uv_back = static_cast<int>(m.UV.size());
  for (int l = 0; l < slices; ++l)
    m.UV.emplace_back((l + 0.5f) / slices, 1.0f);
  // Faces: +b then +a is counter-clockwise seen from outside.
  for (int l = 0; l < slices; ++l) {
    m.face(first, vertex(1, l + 1), vertex(1, l), uv_front + l, uv(1, l + 1), uv(1, l), material);
    for (int k = 1; k + 1 < stacks; ++k) {
      m.face(vertex(k, l), vertex(k, l + 1), vertex(k + 1, l + 1), uv(k, l), uv(k, l + 1), uv(k + 1, l + 1), material);
      m.face(vertex(k, l), vertex(k + 1, l + 1), vertex(k + 1, l), uv(k, l), uv(k + 1, l + 1), uv(k + 1, l), material);
    }
    m.face(vertex(stacks - 1, l), vertex(stacks - 1, l + 1), back, uv(stacks - 1, l), uv(stacks - 1, l + 1),
           uv_back + l, material);
  }
  return first;
}

// Mirror partners of a sphere made by appendSphere (slice l <-> slice (slices - l) % slices).
void sphereMirror(MeshLists& m, int first, int other_first, int stacks, int slices) {
  m.mirror.resize(m.V.size(), -1);
  m.mirror[first] = other_first;
  const int count = 2 + (stacks - 1) * slices;
  m.mirror[first + count - 1] = other_first + count - 1;
  for (int k = 1; k < stacks; ++k)
    for (int l = 0; l < slices; ++l)
      m.mirror[first + 1 + (k - 1) * slices + l] = other_first + 1 + (k - 1) * slices + (slices - l) % slices;
}

// Replaces every row on the -X side by the mirror image of its partner and zeroes x on the midline, so that the
// rows are exactly mirror symmetric. `side` decides the side of each row (the neutral positions).
void symmetriseRows(const std::vector<int>& mirror, const RowsX3d& side, RowsX3d& rows) {
  for (int i = 0; i < static_cast<int>(rows.rows()); ++i) {
    const int m = mirror[i];
    if (m == i) {
      rows(i, 0) = 0.0;
    } else if (side(i, 0) < 0.0) {
      rows.row(i) = rows.row(m);
      rows(i, 0) = -rows(m, 0);
    }
  }
}

} // namespace

void symmetrise(const SampleHeadBuild& build, RowsX3d& delta) {
  symmetriseRows(build.mirror, build.V, delta);
}

RowsX3d skinPositions(const SampleHeadBuild& build, const LidState& left, const LidState& right) {
  const int columns = build.layout.columns;
  auto canonical = [&](const GridVertex& g) { return g.column == 0 || g.column >= columns / 2; };
  RowsX3d P(build.skin_vertex_count, 3);
  // Evaluate the back midline and the +X half (columns/2..columns-1); the -X half is its exact mirror image, so
  // that mirrored vertices match bit for bit.
  for (int i = 0; i < build.skin_vertex_count; ++i) {
    const GridVertex& g = build.grid[i];
    if (!canonical(g)) continue;
    Vector3d p = g.ring >= build.layout.rings ? surfacePoint(build.layout, kPi / 2, 0.0) // the crown pole
                                              : skinPoint(build.layout, g, left, right);
    if (g.column == 0 || g.column == columns / 2 || g.ring >= build.layout.rings) p.x() = 0.0;
    P.row(i) = p.transpose();
  }
  for (int i = 0; i < build.skin_vertex_count; ++i) {
    if (canonical(build.grid[i])) continue;
    const int m = build.mirror[i];
    P.row(i) = P.row(m);
    P(i, 0) = -P(m, 0);
  }
  return P;
}

SampleHeadBuild buildSampleHeadMesh(const SampleHeadOptions& options) {
  assert(options.eye_stacks >= 4 && options.eye_slices >= 8 && options.eye_slices % 2 == 0 &&
         "eyeballs need >= 4 stacks and an even number >= 8 of slices");
  SampleHeadBuild b;
  b.layout = makeGridLayout(options.columns, options.rings);
  const GridLayout& L = b.layout;
  const int C = L.columns, R = L.rings;

  // [SECTION] Skin vertices: ring-major main copies, then the lower copies of the slits, then the crown pole.
  b.grid.resize(static_cast<size_t>(R) * C);
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j)
      b.grid[i * C + j] = GridVertex{i, j, 0, 0};
  std::vector<int> lower_copy(static_cast<size_t>(R) * C, -1); // main index -> its lower copy on a slit
  auto markSlit = [&](int ring, int lo, int hi, int slit) {
    for (int j = lo; j <= hi; ++j) {
      GridVertex& g = b.grid[ring * C + j];
      g.slit = slit;
      if (j == lo || j == hi) continue; // the corners are shared by both lips / lids
      g.side = 1;
      lower_copy[ring * C + j] = static_cast<int>(b.grid.size());
      b.grid.push_back(GridVertex{ring, j, -1, slit});
    }
  };
  markSlit(L.mouth_ring, L.mouth_corner_lo, L.mouth_corner_hi, 1);
  markSlit(L.eye_ring, L.eye_corner_lo, L.eye_corner_hi, 2);
  markSlit(L.eye_ring, C - L.eye_corner_hi, C - L.eye_corner_lo, 3);
  const int pole = static_cast<int>(b.grid.size());
  b.grid.push_back(GridVertex{R, 0, 0, 0});
  b.skin_vertex_count = static_cast<int>(b.grid.size());

  MeshLists m;
  m.mirror.resize(b.skin_vertex_count);
  for (int v = 0; v < b.skin_vertex_count; ++v) {
    const GridVertex& g = b.grid[v];
    if (v == pole) {
      m.mirror[v] = v;
      continue;
    }
    const int partner = g.ring * C + (C - g.column) % C;
    m.mirror[v] = g.side < 0 ? lower_copy[partner] : partner;
  }

  // Positions come from skinPositions (needs the mirror map and grid in `b`).
  b.mirror = m.mirror;
  const RowsX3d skin = skinPositions(b, LidState{}, LidState{});
  m.V.resize(b.skin_vertex_count);
  for (int v = 0; v < b.skin_vertex_count; ++v)
    m.V[v] = skin.row(v).transpose();

  // [SECTION] Skin UVs: the grid's own (s, t) domain, v following the lid warp.
  std::vector<float> u(C + 1);
  for (int j = C / 2; j <= C; ++j)
    u[j] = static_cast<float>(L.columnS(j));
  for (int j = 0; j < C / 2; ++j)
    u[j] = 1.0f - u[C - j];
  auto vOf = [&](const GridVertex& g) {
    const double theta = gridTheta(L, g);
    const double warped = warpedTheta(L, g, LidState{}, LidState{});
    return static_cast<float>(warped == theta ? L.ringT(g.ring) : L.param.tAt(warped));
  };
  m.UV.resize(static_cast<size_t>(R) * (C + 1));
  for (int i = 0; i < R; ++i)
    for (int j = 0; j <= C; ++j)
      m.UV[i * (C + 1) + j] = Eigen::Vector2f(u[j], vOf(b.grid[i * C + j % C]));
  std::vector<int> lower_uv(static_cast<size_t>(R) * C, -1);
  for (int v = R * C; v < pole; ++v) {
    const GridVertex& g = b.grid[v];
    lower_uv[g.ring * C + g.column] = static_cast<int>(m.UV.size());
    m.UV.emplace_back(u[g.column], vOf(g));
  }
  const int pole_uv = static_cast<int>(m.UV.size());
  for (int j = 0; j < C; ++j)
    m.UV.emplace_back(0.5f * (u[j] + u[j + 1]), 1.0f);

  // [SECTION] Skin faces. A ring vertex is used through its upper copy by the quads above the ring and through
  // its lower copy by the quads below it, which is what opens the slits.
  auto position = [&](int i, int j, bool as_top) {
    const int main = i * C + j % C;
    return as_top && lower_copy[main] >= 0 ? lower_copy[main] : main;
  };
  auto texcoord = [&](int i, int j, bool as_top) {
    const int main = i * C + j % C;
    return as_top && lower_uv[main] >= 0 ? lower_uv[main] : i * (C + 1) + j;
  };
  for (int i = 0; i + 1 < R; ++i) {
    for (int j = 0; j < C; ++j) {
      const int a = position(i, j, false), bb = position(i, j + 1, false);
      const int c = position(i + 1, j + 1, true), d = position(i + 1, j, true);
      const int ta = texcoord(i, j, false), tb = texcoord(i, j + 1, false);
      const int tc = texcoord(i + 1, j + 1, true), td = texcoord(i + 1, j, true);
      // Mirror the diagonal on the right half so that the triangulation is mirror symmetric too.
      if (j >= C / 2) {
        m.face(a, bb, c, ta, tb, tc, kMaterialFace);
        m.face(a, c, d, ta, tc, td, kMaterialFace);
      } else {
        m.face(a, bb, d, ta, tb, td, kMaterialFace);
        m.face(bb, c, d, tb, tc, td, kMaterialFace);
      }
    }
  }
  for (int j = 0; j < C; ++j)
    m.face(position(R - 1, j, false), position(R - 1, j + 1, false), pole, texcoord(R - 1, j, false),
           texcoord(R - 1, j + 1, false), pole_uv + j, kMaterialFace);

  // [SECTION] Eyeballs (left then right) and the mouth bag.
  const Vector3d eye_r(kEyeRadius, kEyeRadius, kEyeRadius);
  const Vector3d right_eye(-kEyeCentreL.x(), kEyeCentreL.y(), kEyeCentreL.z());
  b.eye_vertex_begin = static_cast<int>(m.V.size());
  const int left_first = appendSphere(m, kEyeCentreL, eye_r, options.eye_stacks, options.eye_slices, kMaterialEyes);
  const int right_first = appendSphere(m, right_eye, eye_r, options.eye_stacks, options.eye_slices, kMaterialEyes);
  b.eye_vertex_end = static_cast<int>(m.V.size());
  sphereMirror(m, left_first, right_first, options.eye_stacks, options.eye_slices);
  sphereMirror(m, right_first, left_first, options.eye_stacks, options.eye_slices);
  b.mouth_vertex_begin = static_cast<int>(m.V.size());
  const int bag = appendSphere(m, kMouthBagCentre, kMouthBagRadii, kMouthBagStacks, kMouthBagSlices, kMaterialMouth);
  b.mouth_vertex_end = static_cast<int>(m.V.size());
  sphereMirror(m, bag, bag, kMouthBagStacks, kMouthBagSlices);

  // [SECTION] Pack, symmetrise, normals.
  const int nv = static_cast<int>(m.V.size()), nf = static_cast<int>(m.F.size());
  b.mirror = m.mirror;
  b.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v)
    b.V.row(v) = m.V[v].transpose();
  symmetriseRows(b.mirror, b.V, b.V);
  Mesh& mesh = b.mesh;
  mesh.materials = {"M_Face", "M_Eyes", "M_Mouth"};
  mesh.V = b.V.cast<float>();
  mesh.UV.resize(static_cast<Eigen::Index>(m.UV.size()), 2);
  for (size_t k = 0; k < m.UV.size(); ++k)
    mesh.UV.row(static_cast<Eigen::Index>(k)) = m.UV[k].transpose();
  mesh.F.resize(nf, 3);
  mesh.FUV.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    mesh.F.row(f) = m.F[f].transpose();
    mesh.FUV.row(f) = m.FUV[f].transpose();
  }
  mesh.face_material = m.material;
  // Normals are accumulated on the welded surface (a slit's two copies share one normal), so that a field that
  // slides the skin moves both lips of the closed mouth alike.
  std::vector<int> weld(nv);
  for (int v = 0; v < nv; ++v)
    weld[v] = v;
  for (int v = R * C; v < pole; ++v)
    weld[v] = b.grid[v].ring * C + b.grid[v].column;
  b.N = RowsX3d::Zero(nv, 3);
  for (int f = 0; f < nf; ++f) {
    const Vector3d p0 = b.V.row(m.F[f][0]), p1 = b.V.row(m.F[f][1]), p2 = b.V.row(m.F[f][2]);
    const Vector3d n = (p1 - p0).cross(p2 - p0); // twice the area times the unit normal
    for (int c = 0; c < 3; ++c)
      b.N.row(weld[m.F[f][c]]) += n.transpose();
  }
  for (int v = 0; v < nv; ++v) {
    b.N.row(v) = b.N.row(weld[v]);
    const double len = b.N.row(v).norm();
    if (len > 0.0) b.N.row(v) /= len;
  }
  symmetriseRows(b.mirror, b.V, b.N);
  return b;
}

} // namespace engine::sample
