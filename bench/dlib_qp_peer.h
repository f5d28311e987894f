#pragma once
// dlib's solve_qp_using_smo on the full-weight simplex problem: the benchmark's second peer.
#include <Eigen/Core>
#include <dlib/matrix.h>

namespace bench {

// Solves  min_w 0.5 w^T Q w - b^T w  s.t. w >= 0, sum(w) = 1  over the #shapes+1 full weights (neutral first) with
// dlib's SMO. With Q = S^T A^2 S and b = S^T A^2 t this is (half) the region's least-squares fit minus a constant.
class DlibQpPeer {
public:
  // Sets Q, (#shapes+1) squared, symmetric PSD. The benchmark calls it outside the timed region.
  void setQuadratic(const Eigen::Ref<const Eigen::MatrixXd>& Q);

  // Runs SMO until dlib's duality gap  w^T (Q w - b) - min(Q w - b)  drops below eps (so the objective is within
  // eps of the optimum) or max_iterations pass.
  // @param[in]     b  (#shapes+1) linear term
  // @param[in,out] w  in: feasible start (w >= 0, sum 1, used as dlib's alpha), out: the solution
  // @param[in]     eps  > 0, absolute, in the units of the objective
  // @param[in]     max_iterations  > 0
  // @return SMO iterations.
  unsigned long solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> w, double eps,
                      unsigned long max_iterations);

private:
  dlib::matrix<double> Q_;
  dlib::matrix<double, 0, 1> b_, alpha_;
};

} // namespace bench
