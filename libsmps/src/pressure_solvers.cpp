// The PPE solvers: sparse Cholesky (SuiteSparse CHOLMOD) and Jacobi-
// preconditioned conjugate gradients. CHOLMOD analyses (AMD ordering) and
// factorises afresh each solve, since the pattern changes as particles move.
#include <cholmod.h>

#include <stdexcept>

#include "smps/pressure.hpp"

namespace smps {

namespace {

class CholmodSolver final : public PressureSolver {
 public:
  CholmodSolver() {
    cholmod_start(&common_);
    common_.print = 0;
  }
  ~CholmodSolver() override { cholmod_finish(&common_); }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  const char* name() const override { return "CHOLMOD"; }

  SolveStats solve(const CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
    SolveStats stats;
    stats.iterations = 1;
    if (a.rows == 0) {
      x.resize(0);
      return stats;
    }
    // A CSR symmetric matrix read as CSC is the same matrix; stype = 1 makes
    // CHOLMOD read only the upper triangle.
    cholmod_sparse view{};
    view.nrow = view.ncol = static_cast<std::size_t>(a.rows);
    view.nzmax = a.val.size();
    view.p = const_cast<int*>(a.row_ptr.data());
    view.i = const_cast<int*>(a.col.data());
    view.x = const_cast<double*>(a.val.data());
    view.stype = 1;
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1;
    view.packed = 1;

    cholmod_factor* factor = cholmod_analyze(&view, &common_);
    if (!factor) throw std::runtime_error("CHOLMOD: analysis failed");
    cholmod_factorize(&view, factor, &common_);
    if (common_.status == CHOLMOD_NOT_POSDEF) {
      cholmod_free_factor(&factor, &common_);
      stats.converged = false;
      stats.message =
          "CHOLMOD: PPE matrix not positive definite (a fluid body without free-surface particles; "
          "set numerics.compressibility > 0)";
      return stats;
    }
    cholmod_dense rhs{};
    rhs.nrow = static_cast<std::size_t>(a.rows);
    rhs.ncol = 1;
    rhs.nzmax = rhs.nrow;
    rhs.d = rhs.nrow;
    rhs.x = const_cast<double*>(b.data());
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* sol = cholmod_solve(CHOLMOD_A, factor, &rhs, &common_);
    cholmod_free_factor(&factor, &common_);
    if (!sol) throw std::runtime_error("CHOLMOD: solve failed");
    x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(sol->x), a.rows);
    cholmod_free_dense(&sol, &common_);
    stats.residual = relative_residual(a, b, x);
    return stats;
  }

 private:
  cholmod_common common_{};
};

// Conjugate gradients with a Jacobi preconditioner, warm-started from the
// previous pressure. Vectors live in the solver and are reused across steps.
class PcgSolver final : public PressureSolver {
 public:
  PcgSolver(double tolerance, int max_iterations) : tol_(tolerance), max_it_(max_iterations) {}
  const char* name() const override { return "PCG"; }

  SolveStats solve(const CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override {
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

 private:
  double tol_;
  int max_it_;
  Eigen::VectorXd inv_diag_, r_, z_, d_, q_;
};

}  // namespace

std::unique_ptr<PressureSolver> make_pressure_solver(LinearSolverKind kind, double tolerance, int max_iterations) {
  if (kind == LinearSolverKind::Cholmod) return std::make_unique<CholmodSolver>();
  return std::make_unique<PcgSolver>(tolerance, max_iterations);
}

}  // namespace smps
