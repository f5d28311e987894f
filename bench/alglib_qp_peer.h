#pragma once
// ALGLIB's dense QP solver (minqp) set up once per region and re-solved per frame: the benchmark's first peer.
#include <Eigen/Core>
#include <optimization.h>

#include "solver/settings.h"

namespace bench {

// Which minqp algorithm runs.
enum class AlglibAlgorithm {
  dense_ipm, // minqpsetalgodenseipm: interior point, the solver ALGLIB recommends for convex dense QPs
  bleic,     // minqpsetalgobleic: active set on top of L-BFGS; uses the starting point
  dense_aul, // minqpsetalgodenseaul: augmented Lagrangian with a dense preconditioner
};

const char* alglibAlgorithmName(AlglibAlgorithm algorithm);

// Solves  min_x x^T Q x - 2 c^T x  s.t. x >= 0 and sum(x) <= 1 (simplex) or x <= 1 (box) with ALGLIB's minqp, in
// ALGLIB's form  min 0.5 x^T (2Q) x + (-2c)^T x  with minqpsetbc for the bounds and minqpsetlc for the sum.
class AlglibQpPeer {
public:
  // Creates the minqp state with the bounds, the sum constraint (simplex only), unit variable scales and the algorithm.
  // @param[in] n          variables, >= 1
  // @param[in] mode       constraint set
  // @param[in] algorithm  minqp algorithm
  // @param[in] eps        the algorithm's stopping tolerance (IPM: eps; BLEIC: epsx with epsg = epsf = 0;
  //                       AUL: epsx with rho = 1e4 and 12 outer iterations), > 0
  void setup(int n, solver::Constraint mode, AlglibAlgorithm algorithm, double eps);

  // Sets the quadratic term Q (n by n, symmetric PSD). The benchmark calls it outside the timed region.
  void setQuadratic(const Eigen::Ref<const Eigen::MatrixXd>& Q);

  // Solves for one linear term from a starting point.
  // @param[in]  c      n linear term of x^T Q x - 2 c^T x
  // @param[in]  start  n feasible starting point (passed to minqpsetstartingpoint)
  // @param[out] x      n solution
  // @return ALGLIB's termination type (> 0 = success).
  int solve(const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& start,
            Eigen::Ref<Eigen::VectorXd> x);

private:
  int n_ = 0;
  alglib::minqpstate state_;
  alglib::minqpreport report_;
  alglib::real_1d_array b_, start_, x_;
  alglib::real_2d_array a_;
};

} // namespace bench
