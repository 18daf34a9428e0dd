#pragma once
// The linear solver of the PPE, a strategy the scene selects
// (numerics.solver): CHOLMOD (cholmod_solver.hpp), Jacobi-preconditioned CG
// (pcg_solver.hpp) or algebraic-multigrid-preconditioned CG
// (amg_pcg_solver.hpp). Built once by make_pressure_solver.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "smps/pressure/csr_matrix.hpp"
#include "smps/pressure/ppe_assembly.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

struct SolveStats {
  int iterations = 0;
  double residual = 0.0;  // |A x - b| / |b|
  bool converged = true;
  bool setup = false;  // the solver rebuilt what it keeps across solves (an analysis, a hierarchy)
  std::string message;
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // Solves A x = b; x holds the initial guess on entry. A solver may reorder
  // the entries within a's rows during the call (AMG_PCG hands the rows to
  // HYPRE in place); a is as it was when the call returns.
  virtual SolveStats solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  virtual const char* name() const = 0;
  // The layout of the system this solver wants assembled (ppe_assembly.hpp):
  // what it keeps across solves decides which.
  virtual PpeLayout layout() const { return PpeLayout::Reduced; }
};

std::unique_ptr<PressureSolver> make_pressure_solver(LinearSolverKind kind, double tolerance, int max_iterations);

// |A x - b| / |b| (0 when b = 0 and A x = 0).
double relative_residual(const CsrMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

}  // namespace smps
