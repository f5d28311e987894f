#pragma once
// Random rigs and the per-region problem written out densely, for the BlendSolver tests.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "qp_reference.h"

namespace test {

struct Rig {
  Eigen::MatrixXd S; // 3m by (n+1)
  Eigen::MatrixXd A; // m by K
};

inline Rig randomRig(std::mt19937_64& rng, int markers, int shapes, int regions) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Rig rig{Eigen::MatrixXd(3 * markers, shapes + 1), Eigen::MatrixXd(markers, regions)};
  for (int i = 0; i < rig.S.rows(); ++i)
    rig.S(i, 0) = 100.0 * normal(rng);
  for (int j = 1; j <= shapes; ++j)
    for (int i = 0; i < rig.S.rows(); ++i)
      rig.S(i, j) = rig.S(i, 0) + 5.0 * normal(rng);
  for (int k = 0; k < regions; ++k)
    for (int q = 0; q < markers; ++q)
      rig.A(q, k) = uniform(rng);
  return rig;
}

// The region's problem written out densely (coordinate weights a_q^2), for an independent check.
inline LsqProblem regionProblem(const Rig& rig, int k, const Eigen::VectorXd& t,
                                const std::vector<std::uint8_t>& present) {
  const int m = static_cast<int>(rig.A.rows()), n = static_cast<int>(rig.S.cols() - 1);
  LsqProblem p;
  p.D.resize(3 * m, n);
  p.r.resize(3 * m);
  for (int q = 0; q < m; ++q) {
    const double a = present.empty() || present[q] ? rig.A(q, k) : 0.0;
    for (int d = 0; d < 3; ++d) {
      const int row = 3 * q + d;
      for (int i = 0; i < n; ++i)
        p.D(row, i) = a * (rig.S(row, i + 1) - rig.S(row, 0));
      p.r[row] = a * (present.empty() || present[q] ? t[row] - rig.S(row, 0) : 0.0);
    }
  }
  p.Q = p.D.transpose() * p.D;
  p.c = p.D.transpose() * p.r;
  p.constant = p.r.squaredNorm();
  return p;
}

inline Eigen::VectorXd blendOf(const Rig& rig, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  return rig.S.col(0) + (rig.S.rightCols(n).colwise() - rig.S.col(0)) * x;
}

} // namespace test
