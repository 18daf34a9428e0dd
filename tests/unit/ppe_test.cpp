// The PPE system: symmetric, and both solvers agree.
#include <gtest/gtest.h>

#include <random>

#include "particle_block.hpp"
#include "smps/operators/number_density.hpp"
#include "smps/pressure/ppe_assembly.hpp"
#include "smps/pressure/pressure_solver.hpp"

using namespace smps;
using smps::testing::Block;

TEST(Ppe, MatrixIsSymmetricAndSolversAgree) {
  Block b(30, 0.2);
  const Kernel& lap = b.laplacian;
  const auto ref = lattice_reference(lap, 1.0, 2);
  std::vector<double> n;
  number_density(b.pairs(), b.density, n);
  std::vector<std::uint8_t> surface(b.ps.size(), 0);
  for (std::size_t i = 0; i < b.ps.size(); ++i) surface[i] = !b.interior(i, 30, 0.5);
  std::vector<double> source(b.ps.size()), guess(b.ps.size(), 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (auto& s : source) s = u(rng);
  PpeSystem sys;
  assemble_ppe(b.pairs(), b.laplacian, b.ps.kind, surface, source, guess, 4.0 / (ref.lambda * ref.n0), 0.0, sys);
  ASSERT_GT(sys.matrix.rows, 500);
  // Symmetric to the last bit: a_ij and a_ji come from the same |r_ij|.
  EXPECT_TRUE(sys.matrix.is_symmetric(1e-14));

  Eigen::VectorXd p_direct = sys.solution, p_cg = sys.solution;
  auto direct = make_pressure_solver(LinearSolverKind::Cholmod, 0, 0);
  auto cg = make_pressure_solver(LinearSolverKind::Pcg, 1e-12, 10000);
  const SolveStats sd = direct->solve(sys.matrix, sys.rhs, p_direct);
  const SolveStats sc = cg->solve(sys.matrix, sys.rhs, p_cg);
  ASSERT_TRUE(sd.converged);
  ASSERT_TRUE(sc.converged) << sc.message;
  EXPECT_LT(sd.residual, 1e-12);
  EXPECT_LT(sc.residual, 1e-12);
  // |dp|/|p| <= cond(A) * residual; cond(A) of this 30x30 Laplacian is about
  // (30/pi)^2 ~ 100, so 1e-12 residuals give agreement within 1e-9.
  EXPECT_LT((p_direct - p_cg).norm() / p_direct.norm(), 1e-9);
}

