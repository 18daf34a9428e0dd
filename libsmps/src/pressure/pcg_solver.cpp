#include "smps/pressure/pcg_solver.hpp"

namespace smps {

SolveStats PcgSolver::solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  SolveStats stats;
  const int n = a.rows;
  if (n == 0) {
    x.resize(0);
    return stats;
  }
  if (x.size() != n) x.setZero(n);
  inv_diag_.resize(n);
  for (int i = 0; i < n; ++i) {
    double d = 1.0;
    for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k)
      if (a.col[k] == i) d = a.val[k];
    inv_diag_[i] = 1.0 / d;
  }
  const double nb = b.norm();
  if (nb == 0.0) {
    x.setZero();
    return stats;
  }
  a.multiply(x, q_);
  r_ = b - q_;
  z_ = inv_diag_.cwiseProduct(r_);
  d_ = z_;
  double rz = r_.dot(z_);
  double rn = r_.norm();
  int it = 0;
  while (rn > tol_ * nb && it < max_it_) {
    a.multiply(d_, q_);
    const double alpha = rz / d_.dot(q_);
    x += alpha * d_;
    r_ -= alpha * q_;
    z_ = inv_diag_.cwiseProduct(r_);
    const double rz_new = r_.dot(z_);
    d_ = z_ + (rz_new / rz) * d_;
    rz = rz_new;
    rn = r_.norm();
    ++it;
  }
  stats.iterations = it;
  stats.residual = relative_residual(a, b, x);
  stats.converged = rn <= tol_ * nb * 1.0000001 || stats.residual <= tol_;
  if (!stats.converged)
    stats.message = "PCG: no convergence in " + std::to_string(it) + " iterations (residual " +
                    std::to_string(stats.residual) + ")";
  return stats;
}

}  // namespace smps
