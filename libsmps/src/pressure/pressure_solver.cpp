#include "smps/pressure/pressure_solver.hpp"

#include <cmath>

#include "smps/common/parallel.hpp"

#include "smps/pressure/amg_pcg_solver.hpp"
#include "smps/pressure/cholmod_solver.hpp"
#include "smps/pressure/pcg_solver.hpp"

namespace smps {

double relative_residual(const CsrMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  // One pass, no temporaries: a solve per step must not allocate two
  // vectors of the system's size (at 10^5 unknowns each is a fresh mapping
  // whose pages fault in).
  double rr = 0.0, bb = 0.0;
  const int n = a.rows;
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static) reduction(+ : rr, bb)
    for (int i = 0; i < n; ++i) {
      double s = -b[i];
      for (int k = a.row_ptr[i]; k < a.row_ptr[i + 1]; ++k) s += a.val[k] * x[a.col[k]];
      rr += s * s;
      bb += b[i] * b[i];
    }
  });
  const double nr = std::sqrt(rr), nb = std::sqrt(bb);
  return nb > 0.0 ? nr / nb : nr;
}

std::unique_ptr<PressureSolver> make_pressure_solver(LinearSolverKind kind, double tolerance, int max_iterations) {
  switch (kind) {
    case LinearSolverKind::Cholmod: return std::make_unique<CholmodSolver>();
    case LinearSolverKind::AmgPcg: return std::make_unique<AmgPcgSolver>(tolerance, max_iterations);
    case LinearSolverKind::Pcg: break;
  }
  return std::make_unique<PcgSolver>(tolerance, max_iterations);
}

}  // namespace smps
