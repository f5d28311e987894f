#include "dlib_qp_peer.h"

#include <cassert>
#include <dlib/optimization.h>

namespace bench {

void DlibQpPeer::setQuadratic(const Eigen::Ref<const Eigen::MatrixXd>& Q) {
  assert(Q.rows() == Q.cols() && "Q must be square");
  const long n = static_cast<long>(Q.rows());
  Q_.set_size(n, n);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j)
      Q_(i, j) = Q(i, j);
  b_.set_size(n);
  alpha_.set_size(n);
}

unsigned long DlibQpPeer::solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> w, double eps,
                                unsigned long max_iterations) {
  const long n = Q_.nr();
  assert(b.size() == n && w.size() == n && "b and w must match Q");
  for (long i = 0; i < n; ++i) {
    b_(i) = b[i];
    alpha_(i) = w[i];
  }
  const unsigned long iterations = dlib::solve_qp_using_smo(Q_, b_, alpha_, eps, max_iterations);
  for (long i = 0; i < n; ++i)
    w[i] = alpha_(i);
  return iterations;
}

} // namespace bench
