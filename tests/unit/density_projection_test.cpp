// The density projection (step/density_projection.hpp): it moves particles
// and nothing else, leaves a fluid at the lattice's density where it is, and
// closes a compression of the fluid.
#include <gtest/gtest.h>

#include "smps/operators/number_density.hpp"
#include "smps/step/density_projection.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {

constexpr double kDt = 1e-3;

NumericsConfig projected(double relaxation, double max_move) {
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.position_correction = PositionCorrection::DensityProjection;
  num.position_correction_relaxation = relaxation;
  num.position_correction_max = max_move;
  return num;
}

// The fluid squeezed by `e` in height about its bottom row, with a velocity
// field to watch; returns the height of its top row.
double squeeze(Tank& t, double e) {
  const double y0 = 0.5 * Tank::kSpacing;
  double top = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    t.ps.position[i][1] = y0 + (1.0 - e) * (t.ps.position[i][1] - y0);
    t.ps.velocity[i] = Vec<2>(0.1, -0.2 + 0.01 * static_cast<double>(i % 7));
    top = std::max(top, t.ps.position[i][1]);
  }
  return top;
}

double largest_move(const std::vector<Vec<2>>& before, const std::vector<Vec<2>>& after) {
  double worst = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) worst = std::max(worst, (after[i] - before[i]).norm());
  return worst;
}

// The mean of (n - n0) / n0 with the gradient's kernel (the projection's
// volume density) over fluid particles at least `depth` below the surface
// and away from the side walls.
double interior_density_error(Tank& t, double top, double depth) {
  t.disc.use_positions(t.ps.position);
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().gradient, n);
  const double n0 = t.disc.kernels().ref_gradient.n0;
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    const Vec<2>& x = t.ps.position[i];
    if (t.ps.kind[i] != ParticleKind::Fluid || x[1] > top - depth || x[0] < depth || x[0] > Tank::kWidth - depth)
      continue;
    sum += (n[i] - n0) / n0;
    ++count;
  }
  return sum / count;
}

}  // namespace

TEST(DensityProjection, LeavesATankOnItsLatticeWhereItIs) {
  // On the lattice the interior sits at n0 to rounding, and the surface's
  // and the walls' kernel deficits give q < 0, which is clipped: nothing
  // moves but by rounding. The sums are ~30 terms of order 1, so the source
  // is ~1e-14 relative and the displacement ~1e-14 l0; 1e-10 l0 is the
  // bound with room for the solver's 1e-9 relative residual.
  Tank t(projected(1.0, 0.5));
  DensityProjection<2> projection(t.setup.numerics, t.disc.kernels(), Tank::kSpacing);
  const auto before = t.ps.position;
  StepReport rep;
  projection.apply(t.ps, t.disc, 0, Tank::kRho, kDt, rep);
  EXPECT_LT(largest_move(before, t.ps.position), 1e-10 * Tank::kSpacing);
}

TEST(DensityProjection, ClosesACompressionAndLeavesVelocityAndPressureAlone) {
  // The fluid squeezed by e = 2 % in height about its bottom row. The
  // projection (uncapped: its top row moves 0.4 l0) with relaxation 1 removes the whole error to first order;
  // what may remain is O(e^2) (4e-4) plus the mismatch between the MPS
  // Laplacian that solves for q and the gradient that moves the particles,
  // and the Dirichlet surface's effect within a few l0 of it. The bound asks
  // that at least half the interior's error goes in one step, and that the
  // fluid expands (its top moves up), with velocity and pressure untouched.
  Tank t(projected(1.0, 0.5));
  const double e = 0.02;
  const double top = squeeze(t, e);
  const double depth = 5.0 * Tank::kSpacing;
  const double error_before = interior_density_error(t, top, depth);
  ASSERT_GT(error_before, 0.5 * e);
  const auto velocity = t.ps.velocity;
  const auto pressure = t.ps.pressure;
  double mean_y_before = 0.0, mean_y_after = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.ps.kind[i] == ParticleKind::Fluid) mean_y_before += t.ps.position[i][1];

  DensityProjection<2> projection(t.setup.numerics, t.disc.kernels(), Tank::kSpacing);
  StepReport rep;
  projection.apply(t.ps, t.disc, 0, Tank::kRho, kDt, rep);

  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.ps.kind[i] == ParticleKind::Fluid) mean_y_after += t.ps.position[i][1];
  EXPECT_GT(mean_y_after, mean_y_before);
  const double error_after = interior_density_error(t, top, depth);
  EXPECT_LT(std::abs(error_after), 0.5 * error_before) << "before " << error_before << ", after " << error_after;
  EXPECT_EQ(t.ps.velocity, velocity);
  EXPECT_EQ(t.ps.pressure, pressure);
}

TEST(DensityProjection, MovesNoParticleFurtherThanItsCap) {
  // The same squeeze with the default cap of 0.05 l0: the uncapped move of
  // the top rows is 0.4 l0, so the cap binds, and it must hold to rounding.
  Tank t(projected(1.0, 0.05));
  squeeze(t, 0.02);
  const auto before = t.ps.position;
  DensityProjection<2> projection(t.setup.numerics, t.disc.kernels(), Tank::kSpacing);
  StepReport rep;
  projection.apply(t.ps, t.disc, 0, Tank::kRho, kDt, rep);
  const double moved = largest_move(before, t.ps.position);
  EXPECT_LT(moved, 0.05 * Tank::kSpacing * (1.0 + 1e-12));
  EXPECT_GT(moved, 0.04 * Tank::kSpacing);
}
