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

// Largest |-(grad p)/rho + g| / g over the fluid, for the tank's numerics.
double worst_imbalance(Tank& t, bool skip_top_row) {
  WallPressureModel<2> walls(t.setup.numerics, Tank::kRho, t.gravity());
  const auto& kinds = walls.pressure_kinds(t.ps);
  auto gradient = make_pressure_gradient<2>(t.setup.numerics, t.disc.kernels());
  std::vector<std::uint8_t> fluid(t.ps.size());
  for (std::size_t i = 0; i < t.ps.size(); ++i) fluid[i] = t.ps.kind[i] == ParticleKind::Fluid;
  GradientInput<2> in{t.disc.pairs(), kinds, t.ps.pressure, fluid};
  in.dummy_gradient = walls.extrapolation_gradient();
  std::vector<Vec<2>> grad;
  gradient->evaluate(in, grad);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (!fluid[i] || (skip_top_row && t.top_row(i))) continue;
    worst = std::max(worst, (-grad[i] / Tank::kRho + t.gravity()).norm() / Tank::kG);
  }
  return worst;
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
