#pragma once
// Sparse Cholesky factorisation (SuiteSparse CHOLMOD). The symbolic analysis
// (fill-reducing ordering, elimination tree, supernodes) depends only on the
// pattern, so it can be kept while the pattern holds; then a step runs only
// the numeric factorisation. Three ways (CholmodAnalysis):
//   EachSolve          the reduced system, analysed every solve;
//   WhilePatternHolds  the reduced system, analysed again only when its
//                      pattern (the unknowns, the pairs within the Laplacian
//                      radius) differs from the one analysed;
//   PerList            the list layout (every pair of the Verlet list, skin
//                      included, as explicit zeros; surface particles kept
//                      as d p = 0 rows): one analysis per list, but a wider
//                      pattern and so a larger factor.
#include <memory>
#include <vector>

#include "smps/pressure/pressure_solver.hpp"

namespace smps {

enum class CholmodAnalysis { EachSolve, WhilePatternHolds, PerList };

class CholmodSolver final : public PressureSolver {
 public:
  explicit CholmodSolver(CholmodAnalysis analysis = CholmodAnalysis::WhilePatternHolds);
  ~CholmodSolver() override;
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  SolveStats solve(CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) override;
  const char* name() const override { return "CHOLMOD"; }
  PpeLayout layout() const override {
    return analysis_ == CholmodAnalysis::PerList ? PpeLayout::ListPattern : PpeLayout::Reduced;
  }
  long analyses() const { return analyses_; }

 private:
  struct Common;  // cholmod_common and the factor, kept out of this header
  std::unique_ptr<Common> common_;
  CholmodAnalysis analysis_;
  long analyses_ = 0;
  std::vector<int> analysed_row_ptr_, analysed_col_;  // the pattern analysed (WhilePatternHolds)
};

}  // namespace smps
