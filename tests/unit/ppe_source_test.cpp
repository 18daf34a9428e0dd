// The PPE sources vanish for water at rest on its lattice, and the
// divergence-based ones see a uniform compression as a positive source.
#include <gtest/gtest.h>

#include "smps/operators/number_density.hpp"
#include "smps/pressure/ppe_source.hpp"
#include "smps/step/start_state.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {
std::vector<double> source_of(PpeSource kind, Tank& t, double dt) {
  NumericsConfig num = t.setup.numerics;
  num.ppe_source = kind;
  auto source = make_ppe_source<2>(num, t.disc.kernels());
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  StartState<2> start;
  start.compute(t.ps, t.disc);
  SourceInput<2> in{t.disc.pairs(), t.ps.kind, t.ps.velocity, n, Tank::kRho, dt};
  in.start_density = &start.number_density;
  in.start_divergence = &start.divergence;
  std::vector<double> b;
  source->evaluate(in, b);
  return b;
}
}  // namespace

TEST(PpeSource, EverySourceVanishesAtRestInside) {
  // Inside the fluid (a full lattice neighbourhood) n = n0 and div u = 0,
  // so each source is 0 up to rounding: (n - n0)/n0 ~ 1e-15 times
  // rho/dt^2 = 1e9 gives ~1e-6 Pa/m^2, against a physical scale
  // rho g / l0 ~ 1e6 Pa/m^2; 1e-3 separates the two.
  for (PpeSource kind : {PpeSource::NumberDensity, PpeSource::MixedDivergence, PpeSource::ErrorCompensating}) {
    Tank t;
    const auto b = source_of(kind, t, 1e-3);
    for (std::size_t i = 0; i < t.ps.size(); ++i) {
      const auto& x = t.ps.position[i];
      if (t.ps.kind[i] != ParticleKind::Fluid || x[1] > Tank::kDepth - 3 * Tank::kSpacing) continue;
      EXPECT_NEAR(b[i], 0.0, 1e-3) << to_string(kind);
    }
  }
}

TEST(PpeSource, DivergenceSourcesSeeACompression) {
  // u = -c x (a uniform compression, div u = -2c): -(rho/dt) div u = 2 c rho / dt
  // exactly, since the MPS divergence is exact for linear fields on the
  // lattice (the start-of-step terms vanish: n^k = n0 there, and ECS weighs
  // div u^k by |n^k - n0| = 0).
  const double c = 0.1, dt = 1e-3;
  for (PpeSource kind : {PpeSource::MixedDivergence, PpeSource::ErrorCompensating}) {
    Tank t;
    for (std::size_t i = 0; i < t.ps.size(); ++i)
      if (t.ps.kind[i] == ParticleKind::Fluid) t.ps.velocity[i] = -c * (t.ps.position[i] - Vec<2>(0.1, 0.1));
    const auto b = source_of(kind, t, dt);
    const double expected = 2 * c * Tank::kRho / dt;
    for (std::size_t i = 0; i < t.ps.size(); ++i) {
      const auto& x = t.ps.position[i];
      if (t.ps.kind[i] != ParticleKind::Fluid) continue;
      if (x[0] < 0.05 || x[0] > 0.15 || x[1] < 0.05 || x[1] > 0.15) continue;  // away from walls and surface
      EXPECT_NEAR(b[i], expected, 1e-9 * expected) << to_string(kind);
    }
  }
}
