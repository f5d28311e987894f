// MeshRayCast (BVH ray/mesh intersection) and surfaceUv: tiny hand-checked cases, an exhaustive comparison with
// testing every triangle on the sample head, refit after a deformation, and the real ICT head when it is present.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "engine/io/obj_mesh_reader.h"
#include "engine/project/mesh_ray_cast.h"
#include "engine/project/paintable_faces.h"
#include "engine/project/surface_uv.h"
#include "engine/sample/sample_head.h"
#include "shared_data.h"

namespace {

using engine::Mesh;

// Every triangle, the nearest two-sided hit: the reference the hierarchy must reproduce.
engine::RayHit bruteForce(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F, const Eigen::Vector3f& o,
                          const Eigen::Vector3f& d) {
  engine::RayHit best;
  float best_t = std::numeric_limits<float>::max();
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3f a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3f e1 = b - a, e2 = c - a, p = d.cross(e2);
    const float det = e1.dot(p);
    if (std::abs(det) <= 1e-12f * e1.norm() * e2.norm() * d.norm()) continue;
    const Eigen::Vector3f s = o - a, q = s.cross(e1);
    const float u = s.dot(p) / det, v = d.dot(q) / det, t = e2.dot(q) / det;
    if (u < 0 || u > 1 || v < 0 || u + v > 1 || t <= 0 || t >= best_t) continue;
    best_t = t;
    best.face = f, best.t = t, best.barycentric = {1 - u - v, u, v};
  }
  return best;
}

//   v2
//   | \        one unit triangle in z = 0 (UV = position), and a second one behind it at z = -1
//   v0--v1
Mesh twoTriangles() {
  Mesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1, 1, 0, -1, 0, 1, -1;
  m.UV.resize(6, 2);
  m.UV << 0, 0, 1, 0, 0, 1, 0.5f, 0.5f, 0.6f, 0.5f, 0.5f, 0.6f;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 3, 4, 5;
  m.FUV = m.F;
  return m;
}

TEST(MeshRayCast, HitsTheNearestTriangleWithBarycentrics) {
  const Mesh m = twoTriangles();
  engine::MeshRayCast cast;
  cast.build(m.V, m.F);
  // Straight down the z axis through (0.25, 0.5): the front triangle at t = 2.
  const engine::RayHit hit = cast.cast({0.25f, 0.5f, 2.0f}, {0, 0, -1});
  ASSERT_TRUE(hit.hit());
  EXPECT_EQ(hit.face, 0);
  EXPECT_FLOAT_EQ(hit.t, 2.0f);
  EXPECT_NEAR(hit.barycentric[0], 0.25f, 1e-6f);
  EXPECT_NEAR(hit.barycentric[1], 0.25f, 1e-6f);
  EXPECT_NEAR(hit.barycentric[2], 0.5f, 1e-6f);
  // From behind both triangles, looking forward: the back one (two-sided) comes first.
  EXPECT_EQ(cast.cast({0.25f, 0.25f, -3.0f}, {0, 0, 1}).face, 1);
  // t_max stops short of the first triangle; a ray pointing away or passing beside misses.
  EXPECT_FALSE(cast.cast({0.25f, 0.5f, 2.0f}, {0, 0, -1}, 1.5f).hit());
  EXPECT_FALSE(cast.cast({0.25f, 0.5f, 2.0f}, {0, 0, 1}).hit());
  EXPECT_FALSE(cast.cast({0.9f, 0.9f, 2.0f}, {0, 0, -1}).hit()) << "outside the hypotenuse";
  // A ray in the plane of the triangles (parallel) hits nothing.
  EXPECT_FALSE(cast.cast({-1.0f, 0.2f, 0.0f}, {1, 0, 0}).hit());
}

TEST(MeshRayCast, SurfaceUvInterpolatesAndSkipsUnpaintableFaces) {
  const Mesh m = twoTriangles();
  engine::MeshRayCast cast;
  cast.build(m.V, m.F);
  const engine::RayHit front = cast.cast({0.25f, 0.5f, 2.0f}, {0, 0, -1});
  const auto uv = engine::surfaceUv(m, {}, front);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR((*uv - Eigen::Vector2f(0.25f, 0.5f)).norm(), 0.0f, 1e-6f);
  EXPECT_FALSE(engine::surfaceUv(m, {false, true}, front).has_value()) << "face 0 is not on the paintable layout";
  EXPECT_TRUE(engine::surfaceUv(m, {true, false}, front).has_value());
  EXPECT_FALSE(engine::surfaceUv(m, {}, engine::RayHit{}).has_value()) << "no hit, no UV";
  // The back triangle's UVs are not its positions: barycentric interpolation of its own corners.
  const engine::RayHit back = cast.cast({0.5f, 0.25f, -3.0f}, {0, 0, 1});
  const auto back_uv = engine::surfaceUv(m, {}, back);
  ASSERT_TRUE(back_uv.has_value());
  EXPECT_NEAR((*back_uv - Eigen::Vector2f(0.55f, 0.525f)).norm(), 0.0f, 1e-6f);
}

TEST(MeshRayCast, EmptyMeshHitsNothing) {
  engine::MeshRayCast cast;
  cast.build(Mesh::RowsX3f(0, 3), Mesh::RowsX3i(0, 3));
  EXPECT_FALSE(cast.cast({0, 0, 1}, {0, 0, -1}).hit());
}

// Random rays from a sphere around the mesh towards random points inside its box.
void compareWithBruteForce(const Mesh::RowsX3f& V, const Mesh::RowsX3i& F, const engine::MeshRayCast& cast, int rays,
                           int* hits, double* mean_visited) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const Eigen::Vector3f lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  const float radius = (hi - lo).norm();
  *hits = 0;
  double visited = 0.0;
  for (int i = 0; i < rays; ++i) {
    Eigen::Vector3f dir(unit(rng), unit(rng), unit(rng));
    const Eigen::Vector3f origin = centre + radius * dir.normalized();
    const Eigen::Vector3f aim =
        centre + 0.4f * (hi - lo).cwiseProduct(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
    const engine::RayHit got = cast.cast(origin, aim - origin);
    visited += cast.lastVisitedNodes();
    const engine::RayHit want = bruteForce(V, F, origin, aim - origin);
    ASSERT_EQ(got.face, want.face) << "ray " << i;
    if (!want.hit()) continue;
    ++*hits;
    EXPECT_FLOAT_EQ(got.t, want.t) << "ray " << i;
    EXPECT_LT((got.barycentric - want.barycentric).norm(), 1e-6f) << "ray " << i;
  }
  *mean_visited = visited / rays;
}

TEST(MeshRayCast, MatchesTestingEveryTriangleOnTheSampleHead) {
  const engine::SampleHead head = engine::makeSampleHead();
  engine::MeshRayCast cast;
  cast.build(head.neutral.V, head.neutral.F);
  int hits = 0;
  double visited = 0.0;
  compareWithBruteForce(head.neutral.V, head.neutral.F, cast, 400, &hits, &visited);
  EXPECT_GT(hits, 250) << "most rays aim at the head";
  EXPECT_LT(visited, 0.05 * cast.nodeCount())
      << "the hierarchy prunes: visited " << visited << " of " << cast.nodeCount();
}

TEST(MeshRayCast, RefitFollowsADeformedMesh) {
  const engine::SampleHead head = engine::makeSampleHead();
  engine::MeshRayCast cast;
  cast.build(head.neutral.V, head.neutral.F);
  // Bulge the mesh non-uniformly: every box changes, the topology does not.
  Mesh::RowsX3f moved = head.neutral.V;
  for (int v = 0; v < moved.rows(); ++v)
    moved(v, 2) += 0.8f * std::sin(moved(v, 1)) + 0.3f * moved(v, 0);
  cast.refit(moved);
  int hits = 0;
  double visited = 0.0;
  compareWithBruteForce(moved, head.neutral.F, cast, 200, &hits, &visited);
  EXPECT_GT(hits, 100);
}

TEST(MeshRayCast, IctHeadFrontRaysGiveFaceUvs) {
  const std::filesystem::path obj = test_support::sharedData("ict-facekit/generic_neutral_mesh.obj");
  MOCAPBLEND_REQUIRE_SHARED_DATA(obj);
  Mesh mesh;
  const engine::Status read = engine::readObjMesh(obj, mesh);
  ASSERT_TRUE(read.ok()) << read.text();
  std::vector<bool> paintable;
  ASSERT_TRUE(engine::paintableFaces(mesh, {"M_Face"}, obj.string(), paintable).ok());
  engine::MeshRayCast cast;
  cast.build(mesh.V, mesh.F);
  EXPECT_GT(cast.faceCount(), 40000);
  int hits = 0;
  double visited = 0.0;
  compareWithBruteForce(mesh.V, mesh.F, cast, 150, &hits, &visited);
  EXPECT_GT(hits, 50);
  EXPECT_LT(visited, 400.0) << "a cast should visit a few hundred boxes at most, not " << visited;
  // Straight at the face from the front (+Z): a paintable face-tile UV in [0,1]^2.
  const Eigen::Vector3f lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  const engine::RayHit hit = cast.cast({centre.x(), centre.y(), hi.z() + 50.0f}, {0, 0, -1});
  ASSERT_TRUE(hit.hit());
  const auto uv = engine::surfaceUv(mesh, paintable, hit);
  ASSERT_TRUE(uv.has_value()) << "the front of the face is paintable";
  EXPECT_TRUE(uv->x() >= 0.0f && uv->x() <= 1.0f && uv->y() >= 0.0f && uv->y() <= 1.0f) << uv->transpose();
}

} // namespace
