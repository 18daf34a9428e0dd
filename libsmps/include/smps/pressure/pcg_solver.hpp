#pragma once
// Conjugate gradients with a Jacobi preconditioner, warm-started from the
// previous pressure. Vectors live in the solver and are reused across steps.
#include "smps/pressure/pressure_solver.hpp"

namespace smps {

class PcgSolver final : public PressureSolver {
 public:
  PcgSolver(double tolerance, int max_iterations) : tol_(tolerance), max_it_(max_iterations) {}

  SolveStats solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "PCG"; }

 private:
  double tol_;
  int max_it_;
  Eigen::VectorXd inv_diag_, r_, z_, d_, q_;
};

}  // namespace smps
