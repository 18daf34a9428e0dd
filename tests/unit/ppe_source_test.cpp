// The PPE sources vanish for water at rest on its lattice, and the
// divergence-based ones see a uniform compression as a positive source.
#include <gtest/gtest.h>

#include "smps/operators/kernel_set.hpp"
#include "smps/operators/number_density.hpp"
#include "smps/pressure/ppe_source.hpp"
#include "smps/step/start_state.hpp"
#include "smps/surface/surface_cut_support.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {
// `start_error`: (n^k - n0) / n0 to impose on chosen particles, after the
// start state has been computed from the lattice.
std::vector<double> source_of(PpeSource kind, Tank& t, double dt,
                              const std::vector<std::pair<std::size_t, double>>& start_error = {}) {
  NumericsConfig num = t.setup.numerics;
  num.ppe_source = kind;
  auto source = make_ppe_source<2>(num, t.disc.kernels());
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  StartState<2> start;
  start.compute(t.ps, t.disc);
  const double n0 = t.disc.kernels().ref_source_density.n0;
  for (const auto& [i, e] : start_error) start.number_density[i] = n0 * (1.0 + e);
  SourceInput<2> in{t.disc.pairs(), t.ps.kind, t.ps.velocity, n, Tank::kRho, dt};
  in.start_density = &start.number_density;
  in.start_divergence = &start.divergence;
  std::vector<double> b;
  source->evaluate(in, b);
  return b;
}
// b = 0 to rounding at the fluid particles more than 3 l0 under the surface
// (a full neighbourhood for every kernel of these tests).
void expect_zero_inside(const Tank& t, const std::vector<double>& b, PpeSource kind) {
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    const auto& x = t.ps.position[i];
    if (t.ps.kind[i] != ParticleKind::Fluid || x[1] > Tank::kDepth - 3 * Tank::kSpacing) continue;
    EXPECT_NEAR(b[i], 0.0, 1e-3) << to_string(kind);
  }
}
}  // namespace

TEST(PpeSource, EverySourceVanishesAtRestInside) {
  // Inside the fluid (a full lattice neighbourhood) n = n0 and div u = 0,
  // so each source is 0 up to rounding: (n - n0)/n0 ~ 1e-15 times
  // rho/dt^2 = 1e9 gives ~1e-6 Pa/m^2, against a physical scale
  // rho g / l0 ~ 1e6 Pa/m^2; 1e-3 separates the two.
  for (PpeSource kind : {PpeSource::NumberDensity, PpeSource::MixedDivergence, PpeSource::ErrorCompensating}) {
    Tank t;
    expect_zero_inside(t, source_of(kind, t, 1e-3), kind);
  }
}

TEST(PpeSource, SourceDensityKernelIsTheDensityTermsReference) {
  // With numerics.source_density_kernel set apart (the SPH quintic, 3 l0),
  // the density terms compare the start state's density with that kernel's
  // own lattice n0: at rest inside they vanish to rounding as above. Against
  // the rational kernel's n0 the deviation would be of order one (the two
  // kernels' lattice sums differ), 1e9 Pa/m^2 at this dt.
  NumericsConfig num = method_preset(Method::Smps);
  num.source_density_kernel = KernelSpec{KernelType::SphQuintic, 3.0};
  for (PpeSource kind : {PpeSource::MixedDivergence, PpeSource::MixedCorrected, PpeSource::ErrorCompensating}) {
    Tank t(num);
    ASSERT_NE(t.disc.kernels().ref_source_density.n0, t.disc.kernels().ref_density.n0);
    t.setup.numerics.mixed_source_gamma = 0.05;
    expect_zero_inside(t, source_of(kind, t, 1e-3), kind);
  }
}

TEST(PpeSource, SurfaceFallbackReadsTheDensityKernelWhereTheSurfaceCutsTheSupport) {
  // numerics.source_density_surface_fallback, the SPH quintic (3 l0) as the
  // source density kernel, the top row of the tank at rest on the free
  // surface. The support of a fluid particle is cut exactly in the rows less
  // than 3 l0 under that row (3 l0 is the support's edge, where w = 0); there
  // the density term is gamma rho / dt^2 (n^k - n0) / n0 of the rational
  // kernel, elsewhere of the quintic (div u = 0 at rest, so the term is the
  // whole source). Both to rounding: the same sums in the same order.
  NumericsConfig num = method_preset(Method::Smps);
  num.source_density_kernel = KernelSpec{KernelType::SphQuintic, 3.0};
  num.source_density_surface_fallback = true;
  Tank t(num);
  const double gamma = 0.05, dt = 1e-3;
  num.mixed_source_gamma = gamma;
  std::vector<std::uint8_t> surface(t.ps.size(), 0);
  for (std::size_t i = 0; i < t.ps.size(); ++i) surface[i] = t.top_row(i) ? 1 : 0;
  std::vector<std::uint8_t> cut;
  mark_surface_cut_support(t.disc.pairs(), t.disc.kernels().source_density, t.ps.kind, surface, cut);

  StartState<2> start;
  start.compute(t.ps, t.disc);
  ASSERT_EQ(start.density_kernel_density.size(), t.ps.size());
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  const double nq0 = t.disc.kernels().ref_source_density.n0, nr0 = t.disc.kernels().ref_density.n0;
  for (PpeSource kind : {PpeSource::MixedDivergence, PpeSource::MixedCorrected}) {
    num.ppe_source = kind;
    auto source = make_ppe_source<2>(num, t.disc.kernels());
    SourceInput<2> in{t.disc.pairs(), t.ps.kind, t.ps.velocity, n, Tank::kRho, dt};
    in.start_density = &start.number_density;
    in.start_divergence = &start.divergence;
    in.fallback = {&cut, &start.density_kernel_density, nr0};
    std::vector<double> b;
    source->evaluate(in, b);
    std::size_t cut_rows = 0;
    for (std::size_t i = 0; i < t.ps.size(); ++i) {
      if (t.ps.kind[i] != ParticleKind::Fluid) {
        EXPECT_EQ(cut[i], 0) << "only fluid particles";
        continue;
      }
      const double depth = Tank::kDepth - Tank::kSpacing / 2 - t.ps.position[i][1];  // under the top row
      EXPECT_EQ(cut[i] != 0, depth < 3 * Tank::kSpacing - 1e-9) << "depth " << depth;
      if (surface[i]) continue;
      cut_rows += cut[i];
      const double e = cut[i] ? (start.density_kernel_density[i] - nr0) / nr0 : (start.number_density[i] - nq0) / nq0;
      const double expected = gamma * Tank::kRho / (dt * dt) * e;
      EXPECT_NEAR(b[i], expected, 1e-9 * std::abs(expected) + 1e-3) << to_string(kind) << " at depth " << depth;
    }
    EXPECT_GT(cut_rows, 0u);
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

TEST(PpeSource, MixedDensityTermActsOnBothSigns) {
  // At rest div u* = 0 inside, so a mixed source is its density term alone,
  // gamma (rho / dt^2) (n^k - n0) / n0, with the sign of the error: a deficit
  // pulls as a surplus pushes (Tanaka and Masunaga 2010). A term clamped to
  // compression switches a whole lattice row on and off at once (see
  // corrected_mixed_source.hpp). e = 1e-3 gives 5e4 Pa/m^2 at gamma 0.05,
  // dt = 1 ms; the rounding of the lattice's own terms (1e-3 Pa/m^2, the
  // test above) is 2e-8 of it.
  const double dt = 1e-3, e = 1e-3, gamma = 0.05;
  for (PpeSource kind : {PpeSource::MixedDivergence, PpeSource::MixedCorrected}) {
    Tank t;
    t.setup.numerics.mixed_source_gamma = gamma;
    // Two particles inside (a full neighbourhood for every kernel).
    std::size_t a = t.ps.size(), b = t.ps.size();
    for (std::size_t i = 0; i < t.ps.size(); ++i) {
      const auto& x = t.ps.position[i];
      if (t.ps.kind[i] != ParticleKind::Fluid || x[0] < 0.05 || x[1] < 0.05 || x[1] > 0.1) continue;
      if (a == t.ps.size()) a = i;
      else if (b == t.ps.size()) b = i;
    }
    ASSERT_LT(b, t.ps.size());
    const auto src = source_of(kind, t, dt, {{a, e}, {b, -e}});
    const double expected = gamma * Tank::kRho / (dt * dt) * e;
    EXPECT_NEAR(src[a], expected, 1e-6 * expected) << to_string(kind);
    EXPECT_NEAR(src[b], -expected, 1e-6 * expected) << to_string(kind);
  }
}
