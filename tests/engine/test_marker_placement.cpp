// Marker placement: markers on the mesh, moved by a known similarity, come back to their UVs.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "engine/project/vertex_normals.h"
#include "engine/sample/sample_head.h"
#include "engine/suggest/marker_placement.h"

namespace {

struct Placed {
  engine::SampleHead head = engine::makeSampleHead();
  std::vector<bool> paintable;
  std::vector<int> vertices;        // marker vertices
  std::vector<Eigen::Vector2d> uvs; // their UVs
  Eigen::Matrix3Xd markers;         // in "mocap" space
  engine::Similarity truth;         // mocap -> mesh

  Placed() {
    const engine::Mesh& m = head.neutral;
    for (int f = 0; f < m.faceCount(); ++f)
      paintable.push_back(m.face_material[f] == 0);
    // every 37th face-skin corner in the face's UV window, one marker per vertex
    std::vector<bool> taken(m.vertexCount(), false);
    for (int f = 0; f < m.faceCount() && vertices.size() < 48; f += 37) {
      if (!paintable[f]) continue;
      const int v = m.F(f, 0);
      const Eigen::Vector2d uv = m.UV.row(m.FUV(f, 0)).transpose().cast<double>();
      if (taken[v] || uv.x() < 0.3 || uv.x() > 0.7 || uv.y() < 0.3 || uv.y() > 0.85) continue;
      taken[v] = true;
      vertices.push_back(v);
      uvs.push_back(uv);
    }
    // mocap space: millimetres, turned and moved
    truth.scale = 0.1;
    truth.R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
    truth.t = Eigen::Vector3d(1.0, -2.0, 3.0);
    markers.resize(3, static_cast<Eigen::Index>(vertices.size()));
    for (size_t q = 0; q < vertices.size(); ++q) {
      const Eigen::Vector3d p = m.V.row(vertices[q]).transpose().cast<double>();
      markers.col(static_cast<Eigen::Index>(q)) = truth.R.transpose() * (p - truth.t) / truth.scale;
    }
  }
};

void expectRecovered(const Placed& fx, const engine::MarkerPlacement& placement) {
  EXPECT_NEAR(placement.transform.scale, fx.truth.scale, 1e-4);
  EXPECT_LE((placement.transform.R - fx.truth.R).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(placement.rms, 1e-3); // cm
  for (size_t q = 0; q < fx.uvs.size(); ++q)
    EXPECT_LE((placement.uv[q] - fx.uvs[q]).norm(), 1e-3) << "marker " << q;
}

TEST(MarkerPlacement, LandmarksThenIcpRecoverTheKnownUvs) {
  Placed fx;
  ASSERT_GE(fx.vertices.size(), 20u);
  std::vector<std::pair<int, int>> landmarks{
      {0, fx.vertices[0]}, {7, fx.vertices[7]}, {15, fx.vertices[15]}, {19, fx.vertices[19]}};
  engine::MarkerPlacement placement;
  ASSERT_TRUE(engine::placeMarkers(fx.head.neutral, fx.paintable, fx.markers, landmarks, placement).ok());
  EXPECT_TRUE(placement.used_landmarks);
  expectRecovered(fx, placement);
}

TEST(MarkerPlacement, HeadMarkerLandmarksHelpTheStart) {
  // markers 0-3 play the head markers: one face landmark and three head landmarks fix the start, and the face
  // markers alone are placed
  Placed fx;
  const Eigen::Index n = fx.markers.cols() - 4;
  const Eigen::Matrix3Xd head = fx.markers.leftCols(4), face = fx.markers.rightCols(n);
  const int face_count = static_cast<int>(n);
  std::vector<std::pair<int, int>> landmarks{{11, fx.vertices[15]},
                                             {face_count + 0, fx.vertices[0]},
                                             {face_count + 2, fx.vertices[2]},
                                             {face_count + 3, fx.vertices[3]}};
  engine::MarkerPlacement placement;
  ASSERT_TRUE(engine::placeMarkers(fx.head.neutral, fx.paintable, face, landmarks, placement, head).ok());
  EXPECT_TRUE(placement.used_landmarks);
  ASSERT_EQ(placement.uv.size(), static_cast<size_t>(n));
  EXPECT_NEAR(placement.transform.scale, fx.truth.scale, 1e-4);
  for (Eigen::Index q = 0; q < n; ++q)
    EXPECT_LE((placement.uv[q] - fx.uvs[q + 4]).norm(), 1e-3) << "marker " << q;
  // an index past the head markers is named with the whole range
  landmarks.push_back({face_count + 4, fx.vertices[4]});
  const auto status = engine::placeMarkers(fx.head.neutral, fx.paintable, face, landmarks, placement, head);
  EXPECT_NE(status.message.find("marker index " + std::to_string(face_count + 4) + " is out of range (0.." +
                                std::to_string(face_count + 3) + ")"),
            std::string::npos)
      << status.message;
}

TEST(MarkerPlacement, AutomaticStartWithoutLandmarks) {
  Placed fx;
  engine::MarkerPlacement placement;
  ASSERT_TRUE(engine::placeMarkers(fx.head.neutral, fx.paintable, fx.markers, {}, placement).ok());
  EXPECT_FALSE(placement.used_landmarks);
  expectRecovered(fx, placement);
}

TEST(MarkerPlacement, MarkersOffTheSkinLandOnTheClosestPoint) {
  // a marker 2 mm in front of a vertex (markers sit on the skin, not in it) still gets that vertex's UV
  Placed fx;
  engine::Mesh& m = fx.head.neutral;
  Eigen::Matrix3Xd lifted = fx.markers;
  const engine::Mesh::RowsX3f normals = engine::vertexNormals(m.V, m.F);
  const Eigen::Vector3d normal = normals.row(fx.vertices[3]).transpose().cast<double>().normalized();
  lifted.col(3) += fx.truth.R.transpose() * (0.2 * normal) / fx.truth.scale;
  std::vector<std::pair<int, int>> landmarks;
  for (int q : {0, 7, 15, 19})
    landmarks.push_back({q, fx.vertices[q]});
  engine::MarkerPlacement placement;
  ASSERT_TRUE(engine::placeMarkers(m, fx.paintable, lifted, landmarks, placement).ok());
  // the vertex normal is an average, so on the curved skin the foot point sits a little off the vertex
  EXPECT_LE((placement.uv[3] - fx.uvs[3]).norm(), 3e-3);
  // ICP spreads part of the lift over the other markers, so the surface distance is at most the 2 mm lift
  EXPECT_GT(placement.distance[3], 0.1);
  EXPECT_LE(placement.distance[3], 0.2 + 1e-3);
}

TEST(MarkerPlacement, BadInputGivesClearErrors) {
  Placed fx;
  engine::MarkerPlacement placement;
  auto status =
      engine::placeMarkers(fx.head.neutral, fx.paintable, fx.markers, {{0, 1}, {1, 2}, {2, 99999999}}, placement);
  EXPECT_NE(status.message.find("vertex 99999999 is out of range"), std::string::npos) << status.message;
  status =
      engine::placeMarkers(fx.head.neutral, std::vector<bool>(fx.paintable.size(), false), fx.markers, {}, placement);
  EXPECT_NE(status.message.find("no paintable triangles"), std::string::npos);
  status = engine::placeMarkers(fx.head.neutral, fx.paintable, fx.markers.leftCols(2), {}, placement);
  EXPECT_NE(status.message.find("at least 3 face markers, got 2"), std::string::npos);
}

TEST(ClosestPoint, BarycentricRegions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(engine::closestPointBarycentric({0.2, 0.2, 5}, a, b, c).isApprox(Eigen::Vector3d(0.6, 0.2, 0.2), 1e-12));
  EXPECT_EQ(engine::closestPointBarycentric({-1, -1, 0}, a, b, c), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(engine::closestPointBarycentric({2, -0.5, 0}, a, b, c), Eigen::Vector3d(0, 1, 0));
  const Eigen::Vector3d edge = engine::closestPointBarycentric({0.5, -1, 0}, a, b, c);
  EXPECT_NEAR(edge[1], 0.5, 1e-12);
  EXPECT_NEAR(edge[2], 0.0, 1e-12);
}

} // namespace
