// UV coverage, marker Voronoi cells and per-marker region weights m_k(q), against brute-force references (every
// texel against every triangle / every marker), on random and degenerate layouts and on the ICT face UVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "engine/mask/marker_cells.h"
#include "engine/mask/marker_region_weights.h"
#include "engine/mask/uv_coverage.h"
#include "engine/project/rig.h"
#include "shared_data.h"

namespace {

using engine::Mesh;

// [SECTION] Brute-force references

engine::UvCoverage bruteCoverage(const Mesh& mesh, const std::vector<bool>& faces, int width, int height) {
  engine::UvCoverage c{width, height, std::vector<std::uint8_t>(static_cast<size_t>(width) * height, 0)};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double u = engine::texelCenterU(x, width), v = engine::texelCenterV(y, height);
      for (int t = 0; t < mesh.faceCount() && !c.covered[y * width + x]; ++t) {
        if (!faces.empty() && !faces[t]) continue;
        const Eigen::Vector2f a = mesh.UV.row(mesh.FUV(t, 0)), b = mesh.UV.row(mesh.FUV(t, 1)),
                              cc = mesh.UV.row(mesh.FUV(t, 2));
        // Cheap bounding-box reject first, so the full ICT layout stays affordable.
        if (u < std::min({a.x(), b.x(), cc.x()}) - 1e-6 || u > std::max({a.x(), b.x(), cc.x()}) + 1e-6 ||
            v < std::min({a.y(), b.y(), cc.y()}) - 1e-6 || v > std::max({a.y(), b.y(), cc.y()}) + 1e-6)
          continue;
        if (engine::uvTriangleContains(a, b, cc, u, v)) c.covered[y * width + x] = 1;
      }
    }
  return c;
}

std::vector<int> bruteLabels(const engine::UvCoverage& coverage, const Mesh::RowsX2f& uv) {
  std::vector<int> label(coverage.covered.size(), -1);
  for (int y = 0; y < coverage.height; ++y)
    for (int x = 0; x < coverage.width; ++x) {
      if (!coverage.at(x, y)) continue;
      const double u = engine::texelCenterU(x, coverage.width), v = engine::texelCenterV(y, coverage.height);
      int best = -1;
      double best_d = 0;
      for (int q = 0; q < uv.rows(); ++q) {
        const double d = engine::uvDistanceSquared(u, v, uv(q, 0), uv(q, 1));
        if (best < 0 || d < best_d) {
          best = q;
          best_d = d;
        }
      }
      label[y * coverage.width + x] = best;
    }
  return label;
}

Eigen::MatrixXf bruteMeans(const std::vector<int>& label, const engine::MaskImage& masks, const Mesh::RowsX2f& uv) {
  const int markers = static_cast<int>(uv.rows());
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(markers, masks.regions);
  std::vector<int> count(markers, 0);
  for (int y = 0; y < masks.height; ++y)
    for (int x = 0; x < masks.width; ++x) {
      const int q = label[y * masks.width + x];
      if (q < 0) continue;
      ++count[q];
      for (int k = 0; k < masks.regions; ++k)
        sum(q, k) += masks.at(k, x, y);
    }
  Eigen::MatrixXf m(markers, masks.regions);
  for (int q = 0; q < markers; ++q)
    for (int k = 0; k < masks.regions; ++k) {
      if (count[q] > 0) {
        m(q, k) = static_cast<float>(sum(q, k) / count[q]);
      } else {
        // Nearest texel under the marker, computed here independently: floor(u W), floor((1 - v) H), clamped.
        const int x = std::clamp(static_cast<int>(std::floor(uv(q, 0) * masks.width)), 0, masks.width - 1);
        const int y = std::clamp(static_cast<int>(std::floor((1.0 - uv(q, 1)) * masks.height)), 0, masks.height - 1);
        m(q, k) = masks.at(k, x, y);
      }
    }
  return m;
}

engine::MaskImage randomMasks(int width, int height, int regions, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.0f, 1.0f);
  engine::MaskImage masks(width, height, regions);
  for (float& v : masks.data)
    v = value(rng) < 0.2f ? 0.0f : value(rng);
  masks.normalize();
  return masks;
}

// A regular grid of n x n quads over [lo, hi]^2 in UV, each split into two triangles, with jittered inner
// vertices; shared edges everywhere.
Mesh gridMesh(int n, float lo, float hi, float jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> j(-jitter, jitter);
  Mesh mesh;
  mesh.UV.resize((n + 1) * (n + 1), 2);
  mesh.V = Mesh::RowsX3f::Zero((n + 1) * (n + 1), 3);
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c) {
      const bool inner = r > 0 && r < n && c > 0 && c < n;
      mesh.UV(r * (n + 1) + c, 0) = lo + (hi - lo) * c / n + (inner ? j(rng) : 0.0f);
      mesh.UV(r * (n + 1) + c, 1) = lo + (hi - lo) * r / n + (inner ? j(rng) : 0.0f);
    }
  mesh.F.resize(2 * n * n, 3);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const int i = r * (n + 1) + c, t = 2 * (r * n + c);
      mesh.F.row(t) << i, i + 1, i + n + 2;
      mesh.F.row(t + 1) << i, i + n + 2, i + n + 1;
    }
  mesh.FUV = mesh.F;
  mesh.face_material.assign(mesh.F.rows(), -1);
  return mesh;
}

// [SECTION] Point in triangle and coverage

TEST(UvCoverage, TriangleContainsIsInclusiveForBothWindingsAndEmptyWhenDegenerate) {
  const Eigen::Vector2f a(0, 0), b(1, 0), c(0, 1);
  EXPECT_TRUE(engine::uvTriangleContains(a, b, c, 0.25, 0.25));
  EXPECT_TRUE(engine::uvTriangleContains(a, c, b, 0.25, 0.25)); // clockwise
  EXPECT_TRUE(engine::uvTriangleContains(a, b, c, 0.5, 0.0));   // on an edge
  EXPECT_TRUE(engine::uvTriangleContains(a, b, c, 0.5, 0.5));   // on the hypotenuse
  EXPECT_TRUE(engine::uvTriangleContains(a, b, c, 0.0, 0.0));   // a vertex
  EXPECT_FALSE(engine::uvTriangleContains(a, b, c, 0.6, 0.5));
  EXPECT_FALSE(engine::uvTriangleContains(a, b, c, -0.01, 0.5));
  // Zero area: a segment contains nothing, not even its own points.
  EXPECT_FALSE(engine::uvTriangleContains(a, b, Eigen::Vector2f(0.5f, 0), 0.25, 0.0));
}

TEST(UvCoverage, FullSquareHasNoCracksOnTheDiagonal) {
  //  (0,1) +-----+ (1,1)      two triangles share the diagonal (0,0)-(1,1); on an 8x8 image it passes exactly
  //        |   / |            through the 8 texel centres with x + y = 7. Every texel must be covered.
  //        | /   |
  //  (0,0) +-----+ (1,0)
  const Mesh mesh = gridMesh(1, 0.0f, 1.0f, 0.0f, 1);
  const engine::UvCoverage coverage = engine::uvCoverage(mesh, {}, 8, 8);
  EXPECT_EQ(std::count(coverage.covered.begin(), coverage.covered.end(), 1), 64);
}

TEST(UvCoverage, MatchesBruteForceOnJitteredGridsAndRandomTriangles) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    // Part of the grid leaves [0,1] (other UV tile), and some faces are not selected.
    Mesh mesh = gridMesh(9, -0.2f, 0.9f, 0.04f, seed);
    std::mt19937 rng(seed);
    std::vector<bool> faces(mesh.faceCount());
    for (size_t t = 0; t < faces.size(); ++t)
      faces[t] = rng() % 4 != 0;
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{37, 23}, {64, 64}, {1, 1}, {5, 90}}) {
      const engine::UvCoverage fast = engine::uvCoverage(mesh, faces, w, h);
      const engine::UvCoverage slow = bruteCoverage(mesh, faces, w, h);
      ASSERT_EQ(fast.covered, slow.covered) << "seed " << seed << " size " << w << "x" << h;
    }
  }
  // Random (overlapping, slivery, inverted) triangles.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uv(-0.1f, 1.1f);
  Mesh mesh;
  mesh.UV.resize(60, 2);
  for (int i = 0; i < 60; ++i)
    mesh.UV.row(i) << uv(rng), uv(rng);
  mesh.F.resize(20, 3);
  for (int t = 0; t < 20; ++t)
    mesh.F.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
  mesh.FUV = mesh.F;
  EXPECT_EQ(engine::uvCoverage(mesh, {}, 50, 41).covered, bruteCoverage(mesh, {}, 50, 41).covered);
}

// [SECTION] Cells and means

TEST(MarkerCells, MatchRandomMarkersBruteForce) {
  const Mesh mesh = gridMesh(12, 0.02f, 0.97f, 0.02f, 3);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{128, 128}, {97, 61}, {300, 17}}) {
    const engine::UvCoverage coverage = engine::uvCoverage(mesh, {}, w, h);
    for (unsigned seed = 0; seed < 5; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<float> uv(-0.1f, 1.1f);
      const int markers = 1 + static_cast<int>(rng() % 90);
      Mesh::RowsX2f marker_uv(markers, 2);
      for (int q = 0; q < markers; ++q)
        marker_uv.row(q) << uv(rng), uv(rng);
      const engine::MarkerCells cells = engine::markerCells(coverage, marker_uv);
      const std::vector<int> brute = bruteLabels(coverage, marker_uv);
      ASSERT_EQ(cells.label, brute) << w << "x" << h << " seed " << seed;
      for (int q = 0; q < markers; ++q)
        EXPECT_EQ(cells.texel_count[q], std::count(brute.begin(), brute.end(), q));
      const engine::MaskImage masks = randomMasks(w, h, 4, seed);
      const Eigen::MatrixXf m = engine::markerRegionWeights(cells, masks, marker_uv);
      EXPECT_LT((m - bruteMeans(brute, masks, marker_uv)).cwiseAbs().maxCoeff(), 1e-5f);
      EXPECT_LT((m.rowwise().sum().array() - 1.0f).abs().maxCoeff(), 1e-4f);
    }
  }
}

TEST(MarkerCells, TiesOnALatticeGoToTheLowerIndex) {
  // Markers on texel centres of a 4-texel lattice: many texels are exactly equidistant from 2 or 4 markers.
  // The markers are listed in a shuffled order, so "lower index" is not "lower position".
  const int size = 64;
  const Mesh mesh = gridMesh(1, 0.0f, 1.0f, 0.0f, 1);
  const engine::UvCoverage coverage = engine::uvCoverage(mesh, {}, size, size);
  std::vector<Eigen::Vector2f> points;
  for (int y = 2; y < size; y += 8)
    for (int x = 2; x < size; x += 8)
      points.emplace_back(static_cast<float>(engine::texelCenterU(x, size)),
                          static_cast<float>(engine::texelCenterV(y, size)));
  std::shuffle(points.begin(), points.end(), std::mt19937(5));
  Mesh::RowsX2f marker_uv(points.size(), 2);
  for (size_t q = 0; q < points.size(); ++q)
    marker_uv.row(q) = points[q].transpose();
  const engine::MarkerCells cells = engine::markerCells(coverage, marker_uv);
  ASSERT_EQ(cells.label, bruteLabels(coverage, marker_uv));
  // Texel (6, 2) is exactly halfway between the markers at x = 2 and x = 10 on row 2 (4 texels each side).
  int left = -1, right = -1;
  for (size_t q = 0; q < points.size(); ++q) {
    if (points[q] == Eigen::Vector2f(float(engine::texelCenterU(2, size)), float(engine::texelCenterV(2, size))))
      left = static_cast<int>(q);
    if (points[q] == Eigen::Vector2f(float(engine::texelCenterU(10, size)), float(engine::texelCenterV(2, size))))
      right = static_cast<int>(q);
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_EQ(cells.at(6, 2), std::min(left, right));
}

TEST(MarkerCells, DuplicateMarkersOutsideMarkersAndEmptyCells) {
  //   v
  //   1 +-------------+
  //     |  paintable  |   marker 0 and marker 2 share a UV: marker 0 gets the cell, marker 2's is empty.
  //     |   0=2   1   |   marker 3 is far outside every triangle (u = 5) and gets nothing: empty cell.
  //   0 +-------------+   marker 4 sits outside the layout (v = -0.05) but close: it still owns the texels
  //     0             1  u                                    nearest to it along the bottom border.
  const Mesh mesh = gridMesh(1, 0.0f, 1.0f, 0.0f, 1);
  const int size = 32;
  const engine::UvCoverage coverage = engine::uvCoverage(mesh, {}, size, size);
  Mesh::RowsX2f marker_uv(5, 2);
  marker_uv << 0.3f, 0.6f, 0.7f, 0.6f, 0.3f, 0.6f, 5.0f, 0.5f, 0.5f, -0.05f;
  const engine::MarkerCells cells = engine::markerCells(coverage, marker_uv);
  ASSERT_EQ(cells.label, bruteLabels(coverage, marker_uv));
  EXPECT_GT(cells.texel_count[0], 0);
  EXPECT_EQ(cells.texel_count[2], 0);
  EXPECT_EQ(cells.texel_count[3], 0);
  EXPECT_GT(cells.texel_count[4], 0);
  EXPECT_EQ(cells.texel_count[0] + cells.texel_count[1] + cells.texel_count[4], size * size);

  // Masks: region 0 on the left half (x < 16), region 1 on the right half.
  engine::MaskImage masks(size, size, 2);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      masks.at(x < 16 ? 0 : 1, x, y) = 1.0f;
  const Eigen::MatrixXf m = engine::markerRegionWeights(cells, masks, marker_uv);
  EXPECT_LT((m - bruteMeans(cells.label, masks, marker_uv)).cwiseAbs().maxCoeff(), 1e-6f);
  // Marker 0's cell is x < 16 (u < 0.5, the bisector with marker 1) above marker 4's: all region 0.
  EXPECT_FLOAT_EQ(m(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m(1, 1), 1.0f);
  // Empty cells read the texel under the marker: marker 2 at u = 0.3 -> x = 9 (region 0);
  // marker 3 at u = 5 -> clamped to x = 31 (region 1).
  EXPECT_FLOAT_EQ(m(2, 0), 1.0f);
  EXPECT_FLOAT_EQ(m(3, 1), 1.0f);
  // Marker 4 straddles the middle: its cell is symmetric about u = 0.5, so half and half.
  EXPECT_NEAR(m(4, 0), 0.5f, 1e-6f);
}

TEST(MarkerCells, NoCoverageMeansEveryCellIsEmpty) {
  Mesh mesh = gridMesh(1, 2.0f, 3.0f, 0.0f, 1); // entirely in another UV tile
  const engine::UvCoverage coverage = engine::uvCoverage(mesh, {}, 16, 16);
  EXPECT_EQ(std::count(coverage.covered.begin(), coverage.covered.end(), 1), 0);
  Mesh::RowsX2f marker_uv(2, 2);
  marker_uv << 0.1f, 0.9f, 0.9f, 0.1f;
  const engine::MarkerCells cells = engine::markerCells(coverage, marker_uv);
  EXPECT_EQ(std::count(cells.label.begin(), cells.label.end(), -1), 256);
  engine::MaskImage masks(16, 16, 2);
  masks.at(0, 1, 1) = 1.0f;   // under marker 0: x = floor(0.1 * 16) = 1, y = floor(0.1 * 16) = 1
  masks.at(1, 14, 14) = 1.0f; // under marker 1
  masks.normalize();
  const Eigen::MatrixXf m = engine::markerRegionWeights(cells, masks, marker_uv);
  EXPECT_FLOAT_EQ(m(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m(1, 1), 1.0f);
}

// [SECTION] The ICT face layout

TEST(MarkerRegionWeightsIct, FaceCoverageAndCellsMatchBruteForce) {
  const auto dir = test_support::sharedData("ict-facekit");
  MOCAPBLEND_REQUIRE_SHARED_DATA(dir / "generic_neutral_mesh.obj");
  engine::Rig rig;
  const engine::Status s = engine::loadRig({dir / "generic_neutral_mesh.obj", {}, {"M_Face"}}, rig);
  ASSERT_TRUE(s.ok()) << s.text();
  const engine::UvCoverage coverage = engine::uvCoverage(rig.neutral, rig.paintable_faces, 128, 128);
  ASSERT_EQ(coverage.covered, bruteCoverage(rig.neutral, rig.paintable_faces, 128, 128).covered);
  const auto covered = std::count(coverage.covered.begin(), coverage.covered.end(), 1);
  EXPECT_GT(covered, 128 * 128 / 4); // the face fills a good part of its tile...
  EXPECT_LT(covered, 128 * 128);     // ...but not all of it

  // 85 markers at the UVs of random face vertices (like markers placed on the face).
  std::mt19937 rng(85);
  Mesh::RowsX2f marker_uv(85, 2);
  std::vector<int> face_triangles;
  for (int t = 0; t < rig.neutral.faceCount(); ++t)
    if (rig.paintable_faces[t]) face_triangles.push_back(t);
  for (int q = 0; q < 85; ++q) {
    const int t = face_triangles[rng() % face_triangles.size()];
    marker_uv.row(q) = rig.neutral.UV.row(rig.neutral.FUV(t, static_cast<int>(rng() % 3)));
  }
  const engine::UvCoverage fine = engine::uvCoverage(rig.neutral, rig.paintable_faces, 256, 256);
  const engine::MarkerCells cells = engine::markerCells(fine, marker_uv);
  const std::vector<int> brute = bruteLabels(fine, marker_uv);
  ASSERT_EQ(cells.label, brute);
  const engine::MaskImage masks = randomMasks(256, 256, 4, 11);
  const Eigen::MatrixXf m = engine::markerRegionWeights(rig, masks, marker_uv);
  EXPECT_LT((m - bruteMeans(brute, masks, marker_uv)).cwiseAbs().maxCoeff(), 1e-5f);
}

} // namespace
