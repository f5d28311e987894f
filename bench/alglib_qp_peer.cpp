#include "alglib_qp_peer.h"

#include <cassert>

namespace bench {

const char* alglibAlgorithmName(AlglibAlgorithm algorithm) {
  switch (algorithm) {
  case AlglibAlgorithm::dense_ipm:
    return "dense_ipm";
  case AlglibAlgorithm::bleic:
    return "bleic";
  case AlglibAlgorithm::dense_aul:
    return "dense_aul";
  }
  return "?";
}

void AlglibQpPeer::setup(int n, solver::Constraint mode, AlglibAlgorithm algorithm, double eps) {
  assert(n >= 1 && eps > 0.0 && "AlglibQpPeer::setup needs n >= 1 and eps > 0");
  n_ = n;
  alglib::minqpcreate(n, state_);
  b_.setlength(n);
  start_.setlength(n);
  x_.setlength(n);
  a_.setlength(n, n);
  alglib::real_1d_array lower, upper, scale;
  lower.setlength(n);
  upper.setlength(n);
  scale.setlength(n);
  for (int i = 0; i < n; ++i) {
    lower[i] = 0.0;
    upper[i] = 1.0; // implied by the simplex too; explicit bounds help every minqp algorithm
    scale[i] = 1.0; // weights live in [0, 1]
  }
  alglib::minqpsetbc(state_, lower, upper);
  alglib::minqpsetscale(state_, scale);
  if (mode == solver::Constraint::simplex) {
    // one row [1 .. 1 | 1] with type -1: sum(x) <= 1
    alglib::real_2d_array row;
    row.setlength(1, n + 1);
    for (int i = 0; i <= n; ++i)
      row[0][i] = 1.0;
    alglib::integer_1d_array type;
    type.setlength(1);
    type[0] = -1;
    alglib::minqpsetlc(state_, row, type);
  }
  switch (algorithm) {
  case AlglibAlgorithm::dense_ipm:
    alglib::minqpsetalgodenseipm(state_, eps);
    break;
  case AlglibAlgorithm::bleic:
    alglib::minqpsetalgobleic(state_, 0.0, 0.0, eps, 0);
    break;
  case AlglibAlgorithm::dense_aul:
    alglib::minqpsetalgodenseaul(state_, eps, 1e4, 12);
    break;
  }
}

void AlglibQpPeer::setQuadratic(const Eigen::Ref<const Eigen::MatrixXd>& Q) {
  assert(Q.rows() == n_ && Q.cols() == n_ && "Q must be n by n");
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j)
      a_[i][j] = 2.0 * Q(i, j);
  alglib::minqpsetquadraticterm(state_, a_, true);
}

int AlglibQpPeer::solve(const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& start,
                        Eigen::Ref<Eigen::VectorXd> x) {
  assert(c.size() == n_ && start.size() == n_ && x.size() == n_ && "vectors must have n entries");
  for (int i = 0; i < n_; ++i) {
    b_[i] = -2.0 * c[i];
    start_[i] = start[i];
  }
  alglib::minqpsetlinearterm(state_, b_);
  alglib::minqpsetstartingpoint(state_, start_);
  alglib::minqpoptimize(state_);
  alglib::minqpresultsbuf(state_, x_, report_);
  for (int i = 0; i < n_; ++i)
    x[i] = x_[i];
  return static_cast<int>(report_.terminationtype);
}

} // namespace bench
