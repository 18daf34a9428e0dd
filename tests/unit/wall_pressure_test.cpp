// Wall and dummy pressures: which combinations hold water at rest exactly on
// the initial lattice, given the exact hydrostatic pressure.
#include <gtest/gtest.h>

#include "smps/operators/pressure_gradient.hpp"
#include "smps/pressure/known_neighbors.hpp"
#include "smps/step/wall_pressure.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {

// Largest |-(grad p)/rho + g| / g over the fluid below `below` (metres), for
// the tank's numerics, with walls and dummies as the gradient sees them.
double worst_imbalance_below(Tank& t, double below) {
  WallPressureModel<2> walls(t.setup.numerics, Tank::kRho, t.gravity());
  const auto& kinds = walls.pressure_kinds(t.ps);
  auto gradient = make_pressure_gradient<2>(t.setup.numerics, t.disc.kernels());
  std::vector<std::uint8_t> fluid(t.ps.size());
  for (std::size_t i = 0; i < t.ps.size(); ++i) fluid[i] = t.ps.kind[i] == ParticleKind::Fluid;
  GradientInput<2> in{t.disc.pairs(), kinds, t.ps.pressure, fluid};
  in.dummy_gradient = walls.gradient_extrapolation();
  std::vector<Vec<2>> grad;
  gradient->evaluate(in, grad);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (!fluid[i] || t.ps.position[i][1] >= below) continue;
    worst = std::max(worst, (-grad[i] / Tank::kRho + t.gravity()).norm() / Tank::kG);
  }
  return worst;
}

double worst_imbalance(Tank& t, bool skip_top_row) {
  return worst_imbalance_below(t, skip_top_row ? Tank::kDepth - Tank::kSpacing : 1e300);
}

// Below this height no fluid particle's gradient support (3.6 l0) reaches
// the air above the top row: with the dummies carrying pressure, every such
// neighbourhood is the complete, point-symmetric lattice (2 wall and 2 dummy
// layers cover the support).
double below_the_surface_support(const Tank& t) {
  return Tank::kDepth - t.disc.kernels().gradient.radius() - Tank::kSpacing;
}

}  // namespace

TEST(WallPressure, HydrostaticWallsAndOwnReferenceHoldWaterAtRestExactly) {
  // With walls and dummies extrapolated hydrostatically and the symmetric
  // gradient subtracting p_i, the gradient is exact for a linear field
  // wherever L_i is invertible, so the balance holds to rounding: the
  // pressures are ~1e3 Pa and the sums ~10 terms, so ~1e-12 relative.
  NumericsConfig num = method_preset(Method::Smps);
  num.wall_pressure = WallPressure::Hydrostatic;
  num.gradient_reference = PressureReference::Own;
  Tank t(num);
  EXPECT_LT(worst_imbalance(t, false), 1e-9);
}

TEST(WallPressure, TheMinimumReferenceDoesNot) {
  // The paper's p_i_min adds (p_i - p_min) L^-1 sum_j r_ij w_ij / n_j,
  // which vanishes only for a symmetric neighbourhood: below the free
  // surface it leaves a force of several per cent of g. The test records
  // that it is more than 1 % of g, which is why the reference is an option.
  NumericsConfig paper = method_preset(Method::Smps);
  paper.wall_pressure = WallPressure::Hydrostatic;
  Tank smps(paper);
  EXPECT_GT(worst_imbalance(smps, true), 0.01);
}

TEST(WallPressure, GradientDummiesCarryTheLinearExtrapolation) {
  // WALL_SOLVED_GRADIENT_DUMMIES with the gradient subtracting p_i: every
  // neighbour, dummies included, carries the exact linear field, so the
  // corrected gradient is exact to rounding (pressures ~1e3 Pa, ~40 terms:
  // ~1e-12 relative). A dummy left at p = 0 would break this by O(1).
  NumericsConfig num = method_preset(Method::Smps);
  num.wall_pressure = WallPressure::SolvedGradientDummies;
  num.gradient_reference = PressureReference::Own;
  Tank t(num);
  EXPECT_LT(worst_imbalance_below(t, below_the_surface_support(t)), 1e-9);
}

TEST(WallPressure, WithoutThemTheFirstDummyLayerIsMissingAndDrawsTheFluidToTheWall) {
  // WALL_SOLVED leaves the dummies out, and the gradient's support (3.6 l0)
  // reaches the first dummy layer (3 l0 from the first fluid column): that
  // neighbourhood is one-sided, sum_j r_ij w_ij / n_j points away from the
  // wall, and the paper's (p_i - p_min) times it gives a force towards the
  // wall, above rounding. In 3D it draws the corner particles into the
  // channel where three wall lattices meet. With the dummies extrapolated
  // the force on the first column at mid-depth is smaller.
  const auto horizontal_force_at_left_wall = [](WallPressure mode) {
    NumericsConfig num = method_preset(Method::Smps);
    num.wall_pressure = mode;
    Tank t(num);
    WallPressureModel<2> walls(num, Tank::kRho, t.gravity());
    auto gradient = make_pressure_gradient<2>(num, t.disc.kernels());
    std::vector<std::uint8_t> fluid(t.ps.size());
    for (std::size_t i = 0; i < t.ps.size(); ++i) fluid[i] = t.ps.kind[i] == ParticleKind::Fluid;
    GradientInput<2> in{t.disc.pairs(), walls.pressure_kinds(t.ps), t.ps.pressure, fluid};
    in.dummy_gradient = walls.gradient_extrapolation();
    std::vector<Vec<2>> grad;
    gradient->evaluate(in, grad);
    for (std::size_t i = 0; i < t.ps.size(); ++i) {
      const Vec<2>& x = t.ps.position[i];
      if (fluid[i] && x[0] < Tank::kSpacing && std::abs(x[1] - Tank::kDepth / 2) < Tank::kSpacing / 2)
        return -grad[i][0] / Tank::kRho;  // acceleration along +x, away from the wall
    }
    return 0.0;
  };
  const double without = horizontal_force_at_left_wall(WallPressure::Solved);
  const double with = horizontal_force_at_left_wall(WallPressure::SolvedGradientDummies);
  EXPECT_LT(without, -1e-6 * Tank::kG);
  EXPECT_LT(std::abs(with), std::abs(without));
}

TEST(WallPressure, GradientDummiesLeaveThePpeAsSolvedWalls) {
  NumericsConfig num = method_preset(Method::Smps);
  num.wall_pressure = WallPressure::SolvedGradientDummies;
  WallPressureModel<2> walls(num, Tank::kRho, Vec<2>(0.0, -Tank::kG));
  EXPECT_EQ(walls.extrapolation_gradient(), nullptr);
  ASSERT_NE(walls.gradient_extrapolation(), nullptr);
  EXPECT_DOUBLE_EQ((*walls.gradient_extrapolation())[1], -Tank::kRho * Tank::kG);
  Tank t(num);
  EXPECT_EQ(&walls.pressure_kinds(t.ps), &t.ps.kind);
}

TEST(WallPressure, HydrostaticTermsSatisfyThePpeRowsOfWaterAtRest) {
  // Under WALL_HYDROSTATIC the exact linear field satisfies the fluid rows
  // of sum_j a_ij (p_i - p_j) = b_i with b = the known-neighbour terms
  // alone (no source at rest): the rational Laplacian kernel is symmetric
  // in r_ij, so for a linear p the pair sums over a complete neighbourhood
  // cancel exactly on the lattice. Rows within the Laplacian support of the
  // free surface miss the air above and are left out.
  NumericsConfig num = method_preset(Method::Smps);
  num.wall_pressure = WallPressure::Hydrostatic;
  Tank t(num);
  WallPressureModel<2> walls(num, Tank::kRho, t.gravity());
  const auto& kinds = walls.pressure_kinds(t.ps);
  std::vector<std::uint8_t> surface(t.ps.size(), 0);
  for (std::size_t i = 0; i < t.ps.size(); ++i) surface[i] = t.top_row(i);
  KnownNeighbors<2> known{t.disc.pairs(), t.disc.kernels().laplacian, kinds, surface};
  known.dummy_gradient = walls.extrapolation_gradient();
  known.coef = t.disc.kernels().laplacian_coef;
  std::vector<double> b(t.ps.size(), 0.0);
  std::vector<double> surface_value(t.ps.size(), 0.0);
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (surface[i]) surface_value[i] = t.ps.pressure[i];
  known.surface_value = &surface_value;
  add_known_neighbor_terms(known, b);
  const auto& list = t.disc.list();
  const PairGeometry<2> pairs = t.disc.pairs();
  const Kernel& laplacian = t.disc.kernels().laplacian;
  const double coef = t.disc.kernels().laplacian_coef;
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid || surface[i]) continue;
    if (t.ps.position[i][1] > Tank::kDepth - t.disc.kernels().laplacian.radius() - Tank::kSpacing) continue;
    double lhs = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = list.indices()[k];
      const double w = pairs.weight(laplacian, i, k);
      if (w <= 0.0 || kinds[j] == ParticleKind::Dummy) continue;
      lhs += coef * w * (t.ps.pressure[i] - t.ps.pressure[j]);
    }
    worst = std::max(worst, std::abs(lhs - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-9 * scale);
}
