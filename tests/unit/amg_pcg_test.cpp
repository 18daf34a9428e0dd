// The algebraic-multigrid PCG and the CHOLMOD analysis reuse on a PPE
// system: each agrees with a fresh CHOLMOD solve of the reduced system, and
// what they keep across solves is kept.
#include <gtest/gtest.h>

#include <random>

#include "particle_block.hpp"
#include "smps/operators/number_density.hpp"
#include "smps/pressure/amg_pcg_solver.hpp"
#include "smps/pressure/cholmod_solver.hpp"
#include "smps/pressure/ppe_assembly.hpp"

using namespace smps;
using smps::testing::Block;

namespace {

struct Problem {
  Block b{40, 0.2};
  std::vector<std::uint8_t> surface;
  std::vector<double> source, guess;
  double coef = 0.0;

  Problem() {
    const auto ref = lattice_reference(b.laplacian, 1.0, 2);
    coef = 4.0 / (ref.lambda * ref.n0);
    surface.assign(b.ps.size(), 0);
    for (std::size_t i = 0; i < b.ps.size(); ++i) surface[i] = !b.interior(i, 40, 0.5);
    source.resize(b.ps.size());
    guess.assign(b.ps.size(), 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.5, 1.5);
    for (auto& s : source) s = u(rng);
  }
  void assemble(PpeSystem& sys, PpeLayout layout) const {
    assemble_ppe(b.pairs(), b.laplacian, b.ps.kind, surface, source, guess, coef, 0.0, sys, layout, 0);
  }
  // Pressure per particle (0 on the surface).
  static std::vector<double> pressure(const PpeSystem& sys, const std::vector<std::uint8_t>& surface) {
    std::vector<double> p(sys.unknown_of.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (sys.unknown_of[i] >= 0 && !surface[i]) p[i] = sys.solution[sys.unknown_of[i]];
    return p;
  }
};

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, n = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d += (a[i] - b[i]) * (a[i] - b[i]);
    n += b[i] * b[i];
  }
  return std::sqrt(d / n);
}

std::vector<double> reference(const Problem& pb) {
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::Reduced);
  CholmodSolver direct(CholmodAnalysis::EachSolve);
  EXPECT_TRUE(direct.solve(sys.matrix, sys.rhs, sys.solution).converged);
  return Problem::pressure(sys, pb.surface);
}

}  // namespace

// |dp|/|p| <= cond(A) * residual: cond(A) of this 40 x 40 Laplacian is about
// (40/pi)^2 ~ 160, so residuals of 1e-12 give agreement within 1e-9.
TEST(AmgPcg, AgreesWithCholmodAndKeepsItsHierarchy) {
  Problem pb;
  const std::vector<double> p_ref = reference(pb);
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::AllParticles);
  EXPECT_EQ(sys.matrix.rows, static_cast<int>(pb.b.ps.size()));
  EXPECT_TRUE(sys.matrix.is_symmetric(1e-14));
  AmgPcgSolver amg(1e-12, 200);
  const SolveStats s = amg.solve(sys.matrix, sys.rhs, sys.solution);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_TRUE(s.setup);
  EXPECT_GT(amg.levels(), 1);
  EXPECT_LE(s.iterations, 30);
  EXPECT_LT(s.residual, 1e-12);
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref), 1e-9);

  // A new source and surface, same particles and order: the hierarchy is
  // kept and the solve still converges in few iterations.
  for (auto& v : pb.source) v *= 1.3;
  for (std::size_t i = 0; i < pb.surface.size(); ++i)
    if (pb.b.ps.position[i][1] > 37.6) pb.surface[i] = 1;
  const std::vector<double> p_ref2 = reference(pb);
  pb.assemble(sys, PpeLayout::AllParticles);
  const SolveStats s2 = amg.solve(sys.matrix, sys.rhs, sys.solution);
  ASSERT_TRUE(s2.converged) << s2.message;
  EXPECT_FALSE(s2.setup);
  EXPECT_EQ(amg.setups(), 1);
  EXPECT_LE(s2.iterations, 30);
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref2), 1e-9);
}

// The hierarchy setup hands the matrix's rows to HYPRE in place, each with
// its diagonal moved to the front: afterwards every row is as it was.
TEST(AmgPcg, LeavesTheMatrixAsItWas) {
  Problem pb;
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::AllParticles);
  const CsrMatrix before = sys.matrix;
  AmgPcgSolver amg(1e-12, 200);
  const SolveStats s = amg.solve(sys.matrix, sys.rhs, sys.solution);
  ASSERT_TRUE(s.converged) << s.message;
  ASSERT_TRUE(s.setup);
  EXPECT_EQ(sys.matrix.row_ptr, before.row_ptr);
  EXPECT_EQ(sys.matrix.col, before.col);
  EXPECT_EQ(sys.matrix.val, before.val);
}

// A row without its diagonal entry is refused with the row named, and the
// matrix is left alone.
TEST(AmgPcg, RefusesARowWithoutADiagonal) {
  Problem pb;
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::AllParticles);
  CsrMatrix& a = sys.matrix;
  // Row 5 loses its diagonal: give it the column of a neighbour it lacks.
  int d = -1;
  for (int k = a.row_ptr[5]; k < a.row_ptr[6]; ++k)
    if (a.col[static_cast<std::size_t>(k)] == 5) d = k;
  ASSERT_GE(d, 0);
  a.col[static_cast<std::size_t>(d)] = a.rows - 1;
  const CsrMatrix broken = a;
  AmgPcgSolver amg(1e-12, 200);
  try {
    amg.solve(a, sys.rhs, sys.solution);
    ADD_FAILURE() << "a row without a diagonal was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("row 5"), std::string::npos) << e.what();
  }
  EXPECT_EQ(a.col, broken.col);
  EXPECT_EQ(a.val, broken.val);
}

TEST(AmgPcg, DoublePrecisionCycleAgreesToo) {
  Problem pb;
  const std::vector<double> p_ref = reference(pb);
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::AllParticles);
  AmgPcgSolver amg(1e-12, 200, false);
  const SolveStats s = amg.solve(sys.matrix, sys.rhs, sys.solution);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref), 1e-9);
}

// The list layout keeps its pattern while the list lasts, so CHOLMOD
// analyses once; its factor (with the explicit zeros) solves the same
// system, to round-off: cond(A) ~ 160 times a backward error near 1e-15.
TEST(CholmodReuse, AnalysesOncePerListAndAgrees) {
  Problem pb;
  const std::vector<double> p_ref = reference(pb);
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::ListPattern);
  const std::uint64_t pattern = sys.matrix.pattern;
  CholmodSolver chol(CholmodAnalysis::PerList);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref), 1e-11);

  for (std::size_t i = 0; i < pb.surface.size(); ++i)
    if (pb.b.ps.position[i][1] > 37.6) pb.surface[i] = 1;
  const std::vector<double> p_ref2 = reference(pb);
  pb.assemble(sys, PpeLayout::ListPattern);
  EXPECT_EQ(sys.matrix.pattern, pattern);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  EXPECT_EQ(chol.analyses(), 1);
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref2), 1e-11);

  // A rebuilt list is a new pattern.
  pb.b.list.build(pb.b.ps.position, pb.b.ps.kind, 3.7);
  pb.assemble(sys, PpeLayout::ListPattern);
  EXPECT_NE(sys.matrix.pattern, pattern);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  EXPECT_EQ(chol.analyses(), 2);
}

// The reduced system's analysis is kept while its pattern is the same (a
// new source, the same surface) and redone when the surface changes it.
TEST(CholmodReuse, KeepsTheReducedAnalysisWhileThePatternHolds) {
  Problem pb;
  PpeSystem sys;
  pb.assemble(sys, PpeLayout::Reduced);
  CholmodSolver chol(CholmodAnalysis::WhilePatternHolds);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  for (auto& v : pb.source) v *= 1.3;
  const std::vector<double> p_ref = reference(pb);
  pb.assemble(sys, PpeLayout::Reduced);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  EXPECT_EQ(chol.analyses(), 1);
  EXPECT_LT(relative_difference(Problem::pressure(sys, pb.surface), p_ref), 1e-11);
  for (std::size_t i = 0; i < pb.surface.size(); ++i)
    if (pb.b.ps.position[i][1] > 37.6) pb.surface[i] = 1;
  pb.assemble(sys, PpeLayout::Reduced);
  ASSERT_TRUE(chol.solve(sys.matrix, sys.rhs, sys.solution).converged);
  EXPECT_EQ(chol.analyses(), 2);
}
