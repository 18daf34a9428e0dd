#pragma once
// Conjugate gradients preconditioned by one algebraic-multigrid V-cycle.
//
// The hierarchy (coarse grids, interpolation, Galerkin coarse operators)
// comes from HYPRE's BoomerAMG setup: HMIS coarsening, aggressive (two-stage)
// coarsening of the first level, extended+i interpolation truncated to four
// entries a row, strength threshold 0.25. The V-cycle runs here, in single
// precision, on the library's OpenMP threads: one sweep of l1 hybrid
// Gauss-Seidel forward on the way down and backward on the way up (so the
// preconditioner is symmetric), the finest level re-read from each step's
// matrix, a dense factorisation on the coarsest grid. The outer CG runs in
// double precision with the PCG's stopping rule (|r| <= tol |b|), is warm-
// started from the last pressure, and uses the Polak-Ribiere step, which
// tolerates the rounding of a single-precision preconditioner.
//
// The hierarchy is kept from step to step while unknown k stays the same
// particle (the matrix's numbering stamp; hence the AllParticles layout)
// and the iteration count stays near the one right after the last setup:
// the fine level always sees the current matrix, the coarse levels age.
// Once a solve takes more than 1.5 times (and 4 more than) the iterations
// of the first solve after a setup, the next solve sets up again.
#include <memory>

#include "smps/pressure/pressure_solver.hpp"

namespace smps {

namespace detail {
class AmgCycle;  // the hierarchy and the V-cycle, in float or double
}

class AmgPcgSolver final : public PressureSolver {
 public:
  // single_precision: the V-cycle's matrices and vectors in float (half the
  // memory traffic), else double.
  AmgPcgSolver(double tolerance, int max_iterations, bool single_precision = true);
  ~AmgPcgSolver() override;
  AmgPcgSolver(const AmgPcgSolver&) = delete;
  AmgPcgSolver& operator=(const AmgPcgSolver&) = delete;

  SolveStats solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "AMG_PCG"; }
  PpeLayout layout() const override { return PpeLayout::AllParticles; }
  long setups() const { return setups_; }
  int levels() const;

 private:
  std::unique_ptr<detail::AmgCycle> cycle_;
  double tol_;
  int max_it_;
  bool single_;
  long setups_ = 0;
  std::uint64_t numbering_ = 0;  // of the matrix the hierarchy was built from
  int rows_ = -1;
  int iterations_after_setup_ = -1;
  bool rebuild_ = true;
  Eigen::VectorXd r_, z_, d_, q_, x_start_;  // work vectors, reused
};

}  // namespace smps
