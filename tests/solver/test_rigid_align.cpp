// Kabsch rigid alignment for head stabilization.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <random>

#include "solver/rigid_align.h"

namespace {

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

TEST(RigidAlign, RecoversAKnownRigidMotion) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 3 + trial % 6;
    Eigen::Matrix3Xd from(3, n);
    for (int i = 0; i < n; ++i)
      from.col(i) = 50.0 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d t(normal(rng) * 100, normal(rng) * 100, normal(rng) * 100);
    const Eigen::Matrix3Xd to = (R * from).colwise() + t;
    const auto result = solver::rigidAlign(from, to);
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_LE((result.transform.R - R).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((result.transform.t - t).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_NEAR(result.transform.R.determinant(), 1.0, 1e-12);
    EXPECT_LE(result.rms, 1e-8);
  }
}

TEST(RigidAlign, IgnoresMissingPointsAndIsLeastSquaresWithNoise) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal;
  const int n = 12;
  Eigen::Matrix3Xd from(3, n);
  for (int i = 0; i < n; ++i)
    from.col(i) = 80.0 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  const Eigen::Matrix3d R = randomRotation(rng);
  const Eigen::Vector3d t(10, -20, 30);
  Eigen::Matrix3Xd to = (R * from).colwise() + t;
  std::vector<std::uint8_t> present(n, 1);
  present[2] = present[7] = 0;
  to.col(2).setConstant(std::nan("")); // missing, so never read
  to.col(7) += Eigen::Vector3d(1e6, 0, 0);
  for (int i = 0; i < n; ++i)
    if (present[i]) to.col(i) += 0.01 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  const auto result = solver::rigidAlign(from, to, present.data());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(result.used, 10);
  EXPECT_LE((result.transform.R - R).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(result.rms, 0.05);
  // least squares: perturbing the answer cannot lower the residual
  auto residual = [&](const solver::RigidTransform& T) {
    double s = 0;
    for (int i = 0; i < n; ++i)
      if (present[i]) s += (T.apply(from.col(i)) - to.col(i)).squaredNorm();
    return s;
  };
  solver::RigidTransform nudged = result.transform;
  nudged.t.x() += 1e-3;
  EXPECT_GT(residual(nudged), residual(result.transform));
}

TEST(RigidAlign, AMirroredSetStillGivesAProperRotation) {
  Eigen::Matrix3Xd from(3, 4), to(3, 4);
  from << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  to = from;
  to.row(0) *= -1.0; // a reflection: the best proper rotation is not the identity, and det must stay +1
  const auto result = solver::rigidAlign(from, to);
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.transform.R.determinant(), 1.0, 1e-12);
  EXPECT_GT(result.rms, 0.1);
}

TEST(RigidAlign, CollinearOrTooFewPointsGiveAClearError) {
  Eigen::Matrix3Xd line(3, 4);
  line << 0, 1, 2, 3, 0, 2, 4, 6, 0, 3, 6, 9;
  auto result = solver::rigidAlign(line, line);
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.error.find("collinear"), std::string::npos);
  // nearly collinear: 1e-9 off the line over a span of 10
  Eigen::Matrix3Xd almost = line;
  almost(1, 1) += 1e-9;
  EXPECT_FALSE(solver::rigidAlign(almost, almost).ok());
  Eigen::Matrix3Xd two(3, 2);
  two << 0, 1, 0, 0, 0, 1;
  result = solver::rigidAlign(two, two);
  EXPECT_NE(result.error.find("at least 3 points, got 2"), std::string::npos);
  Eigen::Matrix3Xd tri(3, 3);
  tri << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  const std::uint8_t present[] = {1, 0, 1};
  EXPECT_FALSE(solver::rigidAlign(tri, tri, present).ok());
}

} // namespace
