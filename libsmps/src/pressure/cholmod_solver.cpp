// CHOLMOD's common block lives here so that its header stays out of the
// library's public headers.
#include "smps/pressure/cholmod_solver.hpp"

#include <cholmod.h>

#include <stdexcept>

namespace smps {

struct CholmodSolver::Common {
  cholmod_common c{};
  cholmod_factor* factor = nullptr;
  std::uint64_t pattern = 0;  // the matrix pattern `factor` was analysed for
  int rows = -1;
  // Solve workspace, reused (cholmod_solve2 reallocates it only on a size change).
  cholmod_dense *x = nullptr, *y = nullptr, *e = nullptr;
};

CholmodSolver::CholmodSolver(CholmodAnalysis analysis) : common_(std::make_unique<Common>()), analysis_(analysis) {
  cholmod_start(&common_->c);
  common_->c.print = 0;
}

CholmodSolver::~CholmodSolver() {
  auto& k = *common_;
  if (k.factor) cholmod_free_factor(&k.factor, &k.c);
  if (k.x) cholmod_free_dense(&k.x, &k.c);
  if (k.y) cholmod_free_dense(&k.y, &k.c);
  if (k.e) cholmod_free_dense(&k.e, &k.c);
  cholmod_finish(&k.c);
}

SolveStats CholmodSolver::solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  SolveStats stats;
  stats.iterations = 1;
  if (a.rows == 0) {
    x.resize(0);
    return stats;
  }
  auto& k = *common_;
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

  bool analysed = k.factor && k.rows == a.rows;
  if (analysis_ == CholmodAnalysis::EachSolve) analysed = false;
  if (analysis_ == CholmodAnalysis::PerList) analysed = analysed && k.pattern == a.pattern;
  if (analysis_ == CholmodAnalysis::WhilePatternHolds)
    analysed = analysed && analysed_row_ptr_ == a.row_ptr && analysed_col_ == a.col;
  if (!analysed) {
    if (k.factor) cholmod_free_factor(&k.factor, &k.c);
    k.factor = cholmod_analyze(&view, &k.c);
    if (!k.factor) throw std::runtime_error("CHOLMOD: analysis failed");
    k.pattern = a.pattern;
    k.rows = a.rows;
    ++analyses_;
    stats.setup = true;
    if (analysis_ == CholmodAnalysis::WhilePatternHolds) {
      analysed_row_ptr_ = a.row_ptr;
      analysed_col_ = a.col;
    }
  }
  cholmod_factorize(&view, k.factor, &k.c);
  if (k.c.status == CHOLMOD_NOT_POSDEF) {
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
  if (!cholmod_solve2(CHOLMOD_A, k.factor, &rhs, nullptr, &k.x, nullptr, &k.y, &k.e, &k.c))
    throw std::runtime_error("CHOLMOD: solve failed");
  x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(k.x->x), a.rows);
  stats.residual = relative_residual(a, b, x);
  return stats;
}

}  // namespace smps
