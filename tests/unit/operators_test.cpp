// Gradient operators and the PPE system on regular and randomly perturbed
// lattices.
#include <gtest/gtest.h>

#include <random>

#include "smps/lattice.hpp"
#include "smps/operators.hpp"
#include "smps/pressure.hpp"

using namespace smps;

namespace {

struct Block {
  ParticleSet<2> ps;
  NeighborList<2> list;
  PairCache<2> cache;
  Kernel density{KernelType::Rational, 2.1, 2};
  Kernel gradient{KernelType::ModifiedQuintic, 3.6, 2};
  Kernel laplacian{KernelType::Rational, 3.1, 2};
  std::vector<std::uint8_t> all;

  // n x n fluid particles, spacing 1, each displaced by up to `jitter` per axis.
  Block(int n, double jitter, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) ps.add(Vec<2>(i + u(rng), j + u(rng)), Vec<2>::Zero(), ParticleKind::Fluid);
    list.build(ps.position, ps.kind, 3.6 + 0.1);
    cache.update(list, ps.position, &density, &laplacian, &gradient);
    all.assign(ps.size(), 1);
  }
  bool interior(std::size_t i, int n, double margin) const {
    const auto& x = ps.position[i];
    return x[0] > margin && x[1] > margin && x[0] < n - 1 - margin && x[1] < n - 1 - margin;
  }
};

std::vector<double> linear_field(const ParticleSet<2>& ps, const Vec<2>& g, double p0) {
  std::vector<double> p(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) p[i] = p0 + g.dot(ps.position[i]);
  return p;
}

}  // namespace

TEST(SymmetricGradient, ExactForLinearFieldsWithOwnPressure) {
  // With p_i as the reference the sum equals L_i grad p exactly, so the
  // error is rounding in solving a 2x2 system: ~1e-15 cond(L) |grad p|.
  // cond(L) < 1/min_det_ratio = 5 where it does not fall back; 1e-11 is
  // far above the rounding and far below any discretisation error.
  for (double jitter : {0.0, 0.25}) {
    Block b(24, jitter);
    const Vec<2> g(3.0, -2.0);
    const auto p = linear_field(b.ps, g, 10.0);
    std::vector<double> vol;
    volume_density(b.list, b.cache.w_gradient, b.gradient.self_value(), vol);
    SymmetricGradientOptions opt;
    opt.reference = GradientReference::OwnPressure;
    std::vector<Vec<2>> grad;
    GradientTerms<2> terms;
    const std::size_t fallbacks = gradient_symmetric(b.list, b.cache, b.cache.w_gradient, b.cache.w_density,
                                                     b.ps.kind, p, vol, opt, b.all, grad, &terms);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (terms.mps_form[i] || fallbacks == b.ps.size()) continue;
      EXPECT_NEAR((grad[i] - g).norm(), 0.0, 1e-11 * g.norm()) << "particle " << i << " jitter " << jitter;
      ++checked;
    }
    // Only corner particles may fall back; the rest must be checked.
    EXPECT_GT(checked, b.ps.size() * 9 / 10);
  }
}

TEST(MpsGradient, ExactOnRegularLatticeInteriorOnly) {
  // On the perfect square lattice the MPS sum reproduces a linear gradient
  // in the interior (the lattice is symmetric); under a 0.25 l0 jitter it
  // does not. The test records the size of that error: it must exceed 5 %
  // (an O(jitter) error, measured about 15-30 %), while the symmetric
  // gradient above stays exact on the same particles.
  const Vec<2> g(3.0, -2.0);
  Kernel rational(KernelType::Rational, 2.1, 2);
  const double n0 = lattice_reference(rational, 1.0, 2).n0;
  for (double jitter : {0.0, 0.25}) {
    Block b(24, jitter);
    b.cache.update(b.list, b.ps.position, &rational, nullptr, nullptr);
    const auto p = linear_field(b.ps, g, 10.0);
    std::vector<Vec<2>> grad;
    gradient_mps(b.list, b.cache, b.cache.w_density, b.ps.kind, p, n0, GradientReference::OwnPressure, b.all, grad);
    double worst = 0.0, sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!b.interior(i, 24, 3.0)) continue;
      const double e = (grad[i] - g).norm() / g.norm();
      worst = std::max(worst, e);
      sum += e;
      ++count;
    }
    if (jitter == 0.0) {
      EXPECT_LT(worst, 1e-12);
    } else {
      EXPECT_GT(worst, 0.05) << "MPS gradient unexpectedly exact on a perturbed lattice";
      RecordProperty("mps_gradient_mean_relative_error", std::to_string(sum / count));
      RecordProperty("mps_gradient_max_relative_error", std::to_string(worst));
      std::printf("MPS gradient relative error on a 0.25 l0 jitter: mean %.3f, max %.3f\n", sum / count, worst);
    }
  }
}

TEST(Ppe, MatrixIsSymmetricAndSolversAgree) {
  Block b(30, 0.2);
  const Kernel& lap = b.laplacian;
  const auto ref = lattice_reference(lap, 1.0, 2);
  std::vector<double> n;
  number_density(b.list, b.cache.w_density, n);
  std::vector<std::uint8_t> surface(b.ps.size(), 0);
  for (std::size_t i = 0; i < b.ps.size(); ++i) surface[i] = !b.interior(i, 30, 0.5);
  std::vector<double> source(b.ps.size()), guess(b.ps.size(), 0.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (auto& s : source) s = u(rng);
  PpeSystem sys;
  assemble_ppe(b.list, b.cache.w_laplacian, b.ps.kind, surface, source, guess, 4.0 / (ref.lambda * ref.n0), 0.0, sys);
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

TEST(NeighborList, FindsExactlyThePairsWithinRadius) {
  Block b(15, 0.3);
  const double r = b.list.radius();
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    std::vector<std::uint32_t> brute;
    for (std::size_t j = 0; j < b.ps.size(); ++j)
      if (j != i && (b.ps.position[j] - b.ps.position[i]).norm() < r) brute.push_back(static_cast<std::uint32_t>(j));
    std::vector<std::uint32_t> got(b.list.indices().begin() + b.list.begin(i),
                                   b.list.indices().begin() + b.list.end(i));
    EXPECT_EQ(got, brute) << "particle " << i;
  }
}
