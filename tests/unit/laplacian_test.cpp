// The viscous term's two Laplacians (numerics.viscous_laplacian): the
// standard MPS form and the one normalised by the particle's own second
// moment, inside a block of fluid and on its free top row.
#include <gtest/gtest.h>

#include <cmath>

#include "particle_block.hpp"
#include "smps/operators/laplacian.hpp"

using namespace smps;
using smps::testing::Block;

namespace {

constexpr int kN = 16;  // kN x kN particles, spacing 1; the top row y = kN - 1 is the free surface

std::vector<Vec<2>> field(const Block& b, double (*f)(const Vec<2>&)) {
  std::vector<Vec<2>> u(b.ps.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = Vec<2>(f(b.ps.position[i]), 0.0);
  return u;
}

double standard_coef(const Kernel& k) {
  const LatticeReference ref = lattice_reference(k, 1.0, 2);
  return 4.0 / (ref.lambda * ref.n0);
}

// Sums of the kernel over the lattice offsets (dx, dy) with dy <= 0 (a
// site of a flat free surface, fluid below): the lattice's second moment
// S = sum |r|^2 w over all offsets, the half-space's S_half, and the
// half-space's sum dy^2 w.
struct HalfLattice {
  double full = 0.0, half = 0.0, half_yy = 0.0;
  explicit HalfLattice(const Kernel& k) {
    for (int dx = -4; dx <= 4; ++dx)
      for (int dy = -4; dy <= 4; ++dy) {
        const double r = std::hypot(dx, dy);
        if (r == 0.0 || r >= k.radius()) continue;
        const double w = k.value(r);
        full += r * r * w;
        if (dy <= 0) {
          half += r * r * w;
          half_yy += dy * dy * w;
        }
      }
  }
};

}  // namespace

TEST(ViscousLaplacian, BothFormsAreExactForAQuadraticInsideTheLattice) {
  // u = x^2 + 3 y^2 (lap u = 8): on a full lattice neighbourhood the pair
  // sum is (1/2) tr(H) S / d by the lattice's symmetry, so both forms give
  // tr(H) to rounding (sums of ~30 terms of size ~10: 1e-12).
  Block b(kN, 0.0);
  const auto u = field(b, [](const Vec<2>& x) { return x[0] * x[0] + 3.0 * x[1] * x[1]; });
  std::vector<Vec<2>> standard, local;
  laplacian_fluid(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), standard);
  laplacian_fluid_local(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), local);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!b.interior(i, kN, b.laplacian.radius())) continue;
    EXPECT_NEAR(standard[i][0], 8.0, 1e-11) << "particle " << i;
    EXPECT_NEAR(local[i][0], 8.0, 1e-11) << "particle " << i;
    EXPECT_NEAR(local[i][1], 0.0, 1e-11);
    ++checked;
  }
  EXPECT_GT(checked, 50u);
}

TEST(ViscousLaplacian, TheLocalFormKeepsMostOfTheViscousForceAtAFreeSurface) {
  // u = (y - y_s)^2, stress-free at the top row y_s (u_y = 0 there), lap u
  // = 2. On the top row, away from the block's sides, the pair sum runs over
  // the half lattice below: sum dy^2 w. The standard form divides it by the
  // full lattice's moment and gives 4 (sum dy^2 w) / S = 1, half the value
  // (dy^2 carries half of S over the half lattice's rows dy < 0); the local
  // form divides by the half lattice's own moment: 4 (sum dy^2 w) / S_half,
  // 1.67 for the rational kernel of radius 3.1.
  Block b(kN, 0.0);
  const double ys = kN - 1;
  const auto u = field(b, [](const Vec<2>& x) { return (x[1] - (kN - 1)) * (x[1] - (kN - 1)); });
  std::vector<Vec<2>> standard, local;
  laplacian_fluid(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), standard);
  laplacian_fluid_local(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), local);
  const HalfLattice sums(b.laplacian);
  const double expected_local = 4.0 * sums.half_yy / sums.half;
  ASSERT_GT(expected_local, 1.5);  // closer to 2 than the standard's 1 by more than half the gap
  std::size_t checked = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    const Vec<2>& x = b.ps.position[i];
    if (x[1] != ys || x[0] < b.laplacian.radius() || x[0] > kN - 1 - b.laplacian.radius()) continue;
    EXPECT_NEAR(standard[i][0], 1.0, 1e-11) << "particle " << i;
    EXPECT_NEAR(local[i][0], expected_local, 1e-11) << "particle " << i;
    ++checked;
  }
  EXPECT_GT(checked, 5u);
}

TEST(ViscousLaplacian, AUniformFlowFeelsNoViscousForce) {
  // u_j - u_i = 0 for every pair, on a jittered block and at its edges.
  Block b(kN, 0.2);
  std::vector<Vec<2>> u(b.ps.size(), Vec<2>(0.7, -1.3)), local;
  laplacian_fluid_local(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), local);
  for (std::size_t i = 0; i < b.ps.size(); ++i) EXPECT_EQ(local[i], Vec<2>::Zero()) << "particle " << i;
}

TEST(ViscousLaplacian, ASparseNeighbourhoodIsAtMostTwiceAsStiffAsTheStandardForm) {
  // A 2 x 2 cluster (spray): each particle's moment, two neighbours at 1
  // (|r|^2 w = 2.1 each) and one at sqrt 2 (2.38), 6.6 in all, is below half
  // the lattice's (46.5 / 2), so the local form takes half the lattice's
  // moment and is exactly twice the standard form, not the 7 times that
  // dividing by its own moment would give.
  Block b(2, 0.0);
  std::vector<Vec<2>> u(b.ps.size()), standard, local;
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = Vec<2>(0.3 * i, 1.0 - 0.5 * i * i);
  laplacian_fluid(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), standard);
  laplacian_fluid_local(b.pairs(), b.laplacian, b.ps.kind, u, standard_coef(b.laplacian), local);
  const HalfLattice sums(b.laplacian);
  ASSERT_GT(0.5 * sums.full, 6.6);
  for (std::size_t i = 0; i < u.size(); ++i) {
    ASSERT_GT(standard[i].norm(), 0.1);
    EXPECT_LT((local[i] - 2.0 * standard[i]).norm(), 1e-12 * standard[i].norm()) << "particle " << i;
  }
}
