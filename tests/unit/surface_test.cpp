// Free-surface detection and the surface Dirichlet value on the tank's
// initial lattice.
#include <gtest/gtest.h>

#include <cmath>

#include "smps/surface/eigenvalue_scan.hpp"
#include "smps/surface/surface_detector.hpp"
#include "smps/surface/surface_dirichlet.hpp"
#include "smps/operators/number_density.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {

// The flags that the scene's surface rule sets at the discretisation's
// positions, with the number density computed there.
template <int Dim>
std::vector<std::uint8_t> surface_flags(const NumericsConfig& num, const Discretisation<Dim>& disc,
                                        const std::vector<ParticleKind>& kind, double l0) {
  std::vector<double> n;
  number_density(disc.pairs(), disc.kernels().density, n);
  std::vector<std::uint8_t> flag;
  make_surface_detector<Dim>(num, disc.kernels(), l0)->detect({disc.pairs(), disc.kernels().density, kind, n}, flag);
  return flag;
}

}  // namespace

TEST(EigenvalueScan, FlagsTheTopRowAndNothingInside) {
  NumericsConfig num = method_preset(Method::Smps);
  num.surface_rule = SurfaceRule::EigenvalueScan;
  Tank t(num);
  const std::vector<std::uint8_t> flag = surface_flags(num, t.disc, t.ps.kind, Tank::kSpacing);
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    EXPECT_EQ(flag[i] != 0, t.top_row(i)) << "fluid particle at " << t.ps.position[i].transpose();
  }
}

TEST(EigenvalueScan, IgnoresTheNumberDensity) {
  // A compressed top row has n* > beta n0, which the density test misses;
  // the scan depends on the neighbours' directions only, so scaling every n
  // up changes nothing.
  NumericsConfig num = method_preset(Method::Smps);
  Tank t(num);
  std::vector<double> n(t.ps.size(), 10.0 * t.disc.kernels().ref_density.n0);
  EigenvalueScanSurface<2> scan(t.disc.kernels().ref_density.n0, Tank::kSpacing);
  std::vector<std::uint8_t> flag;
  scan.detect({t.disc.pairs(), t.disc.kernels().density, t.ps.kind, n}, flag);
  std::size_t top = 0, flagged_top = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.top_row(i)) {
      ++top;
      flagged_top += flag[i];
    }
  EXPECT_EQ(flagged_top, top);
}

// A 3D tank's top corner, where two walls meet the free surface: the walls
// above the water pull the neighbour centroid of the corner particle back
// towards it (0.21 l0 on the lattice, against 0.38 l0 mid-surface), so with
// dry walls counted the corner leaves the surface as soon as it moves. In
// the 3D tank at rest it moves (0.12, 0.12, -0.15) l0 in the first 50 ms.
TEST(DistributionSurface, KeepsTheTopCornerOfA3dTankWhenItMoves) {
  constexpr double l0 = 0.02, side = 0.2;
  SceneSetup setup;
  setup.dimension = 3;
  setup.spacing = l0;
  setup.gravity = {0.0, 0.0, -9.81};
  FluidRegionSpec water;
  water.box = {{0, 0, 0}, {side, side, side}};
  setup.fluid.push_back(water);
  WallSpec tank;
  tank.box = {{0, 0, 0}, {side, side, side + 0.1}};
  setup.walls.push_back(tank);
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.surface_rule = SurfaceRule::Distribution;
  setup.numerics = num;
  ParticleSet<3> ps = build_particles<3>(setup);
  const Vec<3> centre(side / 2, side / 2, 0.0);
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec<3>& x = ps.position[i];
    if (ps.kind[i] != ParticleKind::Fluid || x[2] < side - l0) continue;
    if (std::abs(x[0] - centre[0]) > side / 2 - l0 && std::abs(x[1] - centre[1]) > side / 2 - l0) corners.push_back(i);
  }
  ASSERT_EQ(corners.size(), 4u);
  for (const std::size_t i : corners) {
    Vec<3> inward = centre - ps.position[i];
    inward[2] = 0.0;
    ps.position[i] += 0.12 * l0 * std::sqrt(2.0) * inward.normalized() + Vec<3>(0, 0, -0.15 * l0);
  }
  Discretisation<3> disc(setup.numerics, l0);
  disc.refresh(ps, 0);
  disc.use_positions(ps.position);
  const std::vector<std::uint8_t> flag = surface_flags(num, disc, ps.kind, l0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    EXPECT_EQ(flag[i] != 0, ps.position[i][2] > side - 1.5 * l0) << "fluid particle at " << ps.position[i].transpose();
  }
}

// The wall particles level with the top row are wet and stay in the
// centroid: without them the second row's particle at a wall sits 0.13 l0
// off its centroid on the lattice, and 0.35 l0 once it has moved 0.1 l0 up
// and 0.1 l0 away from the wall (a wall particle leaves its density radius),
// which puts it on the surface; with them, 0.015 and 0.044 l0.
TEST(DistributionSurface, KeepsTheSecondRowAtAWallInsideWhenItMoves) {
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.surface_rule = SurfaceRule::Distribution;
  Tank t(num);
  constexpr double l0 = Tank::kSpacing;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    const Vec<2>& x = t.ps.position[i];
    const bool second_row = x[1] > Tank::kDepth - 2 * l0 && x[1] < Tank::kDepth - l0;
    const bool at_wall = x[0] < l0 || x[0] > Tank::kWidth - l0;
    if (t.ps.kind[i] != ParticleKind::Fluid || !second_row || !at_wall) continue;
    t.ps.position[i] += Vec<2>(x[0] < l0 ? 0.1 * l0 : -0.1 * l0, 0.1 * l0);
  }
  t.disc.use_positions(t.ps.position);
  const std::vector<std::uint8_t> flag = surface_flags(num, t.disc, t.ps.kind, l0);
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    EXPECT_EQ(flag[i] != 0, t.top_row(i)) << "fluid particle at " << t.ps.position[i].transpose();
  }
}

// A wall particle of the tank's floor whose fluid above has risen a little
// (at the H/40 tank's bottom corner, 0.1 l0 by t = 1.5 s) falls below
// beta n0 by density. It is under the whole depth of water, not on the free
// surface: p = 0 there pulls the pressure of the whole tank down by half
// for a step and up by as much the next. A wall is on the surface only
// where the water ends: where no fluid is within its density radius, or
// where its fluid neighbours are themselves on the surface.
TEST(DistributionSurface, LeavesASubmergedWallInsideWhenTheFluidAboveItRises) {
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.surface_rule = SurfaceRule::Distribution;
  Tank t(num);
  constexpr double l0 = Tank::kSpacing;
  const Vec<2> floor_wall(1.5 * l0, -0.5 * l0);
  std::size_t w = t.ps.size();
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] == ParticleKind::Wall && (t.ps.position[i] - floor_wall).norm() < 0.01 * l0) w = i;
    if (t.ps.kind[i] == ParticleKind::Fluid && (t.ps.position[i] - floor_wall).norm() < 1.2 * l0)
      t.ps.position[i][1] += 0.15 * l0;
  }
  ASSERT_LT(w, t.ps.size());
  t.disc.use_positions(t.ps.position);
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  ASSERT_LT(n[w], num.surface_beta * t.disc.kernels().ref_density.n0);  // the density test alone flags it
  const std::vector<std::uint8_t> flag = surface_flags(num, t.disc, t.ps.kind, l0);
  EXPECT_EQ(flag[w], 0);
  // Above the water the density test decides, as before.
  const double wall_limit = num.surface_beta * t.disc.kernels().ref_density.n0;
  std::size_t dry = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Wall) continue;
    const double y = t.ps.position[i][1];
    if (y < Tank::kDepth - 3 * l0) EXPECT_EQ(flag[i], 0) << "submerged wall at " << t.ps.position[i].transpose();
    if (y > Tank::kDepth + 3 * l0) {
      EXPECT_EQ(flag[i] != 0, n[i] < wall_limit) << "dry wall at " << t.ps.position[i].transpose();
      dry += flag[i];
    }
  }
  EXPECT_GT(dry, 0u);
}

TEST(SurfaceDirichlet, ExtrapolatedValueIsHalfASpacingOfHydrostaticHead) {
  // On the lattice with the exact field, the least-squares gradient at a top
  // particle is rho g exactly (a linear field), and the outward normal is +y
  // away from the side walls, so p_s = (l0/2) rho g to rounding.
  NumericsConfig num = method_preset(Method::Smps);
  num.surface_pressure = SurfacePressure::Extrapolated;
  Tank t(num);
  std::vector<std::uint8_t> surface(t.ps.size(), 0);
  for (std::size_t i = 0; i < t.ps.size(); ++i) surface[i] = t.top_row(i);
  auto model = make_surface_dirichlet<2>(num, Tank::kSpacing);
  std::vector<double> value;
  model->values({t.disc.pairs(), t.disc.kernels().density, t.ps.kind, surface, t.ps.pressure}, value);
  const double expected = 0.5 * Tank::kSpacing * Tank::kRho * Tank::kG;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (!surface[i]) continue;
    const double x = t.ps.position[i][0];
    if (x < 4 * Tank::kSpacing || x > Tank::kWidth - 4 * Tank::kSpacing) continue;  // corners: normal tilts
    EXPECT_NEAR(value[i], expected, 1e-9 * expected) << "at x = " << x;
  }
}

TEST(SurfaceDirichlet, ViscousStressIsTwiceMuTimesTheNormalStrainRate) {
  // u = (e x + w y, -e y - w x): a uniform strain rate plus a rotation. The
  // least-squares velocity gradient of a linear field is exact, and on the
  // flat top n = +y, so p_s = 2 mu n . grad(u) . n = -2 mu e to rounding;
  // the rotation has no normal part. A top particle whose neighbourhood
  // reaches the side wall is at the contact line and keeps p = 0, and so
  // does every particle of an inviscid fluid.
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.surface_pressure = SurfacePressure::ViscousStress;
  Tank t(num);
  const double e = 2.0, w = 0.7, mu = 4.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    const Vec<2>& x = t.ps.position[i];
    t.ps.velocity[i] = Vec<2>(e * x[0] + w * x[1], -e * x[1] - w * x[0]);
  }
  std::vector<std::uint8_t> surface(t.ps.size(), 0);
  for (std::size_t i = 0; i < t.ps.size(); ++i) surface[i] = t.top_row(i);
  auto model = make_surface_dirichlet<2>(num, Tank::kSpacing);
  SurfaceDirichletInput<2> in{t.disc.pairs(), t.disc.kernels().density, t.ps.kind, surface, t.ps.pressure};
  in.velocity = &t.ps.velocity;
  in.dynamic_viscosity = mu;
  in.lattice_neighbors = t.disc.kernels().ref_density.neighbors;
  std::vector<double> value;
  model->values(in, value);
  const double expected = -2.0 * mu * e, reach = t.disc.kernels().density.radius();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    const double x = t.ps.position[i][0];
    if (!surface[i]) {
      EXPECT_EQ(value[i], 0.0);
    } else if (x < reach || x > Tank::kWidth - reach) {
      EXPECT_EQ(value[i], 0.0) << "contact line at x = " << x;
    } else {
      EXPECT_NEAR(value[i], expected, 1e-9 * std::abs(expected)) << "at x = " << x;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10u);
  in.dynamic_viscosity = 0.0;
  model->values(in, value);
  for (double v : value) EXPECT_EQ(v, 0.0);
}

namespace {

// Fluid particles at the given positions (units of l0 = 1), with their pair
// geometry and number density under the preset's kernels.
struct Cluster {
  NumericsConfig num;
  KernelSet kernels;
  ParticleSet<2> ps;
  NeighborList<2> list;
  std::vector<double> n;

  Cluster(NumericsConfig numerics, std::initializer_list<Vec<2>> points)
      : num(numerics), kernels(numerics, 1.0, 2) {
    for (const Vec<2>& x : points) ps.add(x, Vec<2>::Zero(), ParticleKind::Fluid);
    list.build(ps.position, ps.kind, kernels.max_radius());
    number_density(PairGeometry<2>(list, ps.position), kernels.density, n);
  }
  std::vector<std::uint8_t> surface() const {
    std::vector<std::uint8_t> flag;
    make_surface_detector<2>(num, kernels, 1.0)->detect({{list, ps.position}, kernels.density, ps.kind, n}, flag);
    return flag;
  }
};

// Three spray particles as a dam break's splash leaves them: two squeezed to
// 0.28 l0 by one step's motion, a third 1.6 l0 away.
const std::initializer_list<Vec<2>> kSqueezedSpray = {Vec<2>(0.0, 0.0), Vec<2>(0.2, 0.19), Vec<2>(-1.45, -0.75)};

}  // namespace

TEST(SprayGuard, TheDensityTestTakesASqueezedSprayPairForInterior) {
  // The failure the guard is for: w = 2.1/r - 1 at r = 0.28 alone exceeds
  // beta n0 (n0 = 6.5 on the lattice), so the pair passes as interior.
  Cluster c(method_preset(Method::Smps), kSqueezedSpray);
  ASSERT_GT(c.n[0], c.num.surface_beta * c.kernels.ref_density.n0);
  const auto flag = c.surface();
  EXPECT_EQ(flag[0], 0);
  EXPECT_EQ(flag[1], 0);
}

TEST(SprayGuard, FlagsEverySparseParticle) {
  NumericsConfig num = method_preset(Method::Smps);
  num.spray_neighbor_ratio = 0.5;  // fewer than 6 of the lattice's 12 neighbours
  Cluster c(num, kSqueezedSpray);
  for (std::uint8_t f : c.surface()) EXPECT_EQ(f, 1);
}

TEST(SprayGuard, FlagsNothingThatTheRuleLeavesInterior) {
  // On the tank's lattice every fluid particle has at least 8 of the
  // lattice's 12 neighbours within the density radius (walls and dummies
  // count; 8 on the top row), more than half: the guard adds nothing.
  NumericsConfig guarded = method_preset(Method::Smps);
  guarded.spray_neighbor_ratio = 0.5;
  Tank t(guarded);
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  std::vector<std::uint8_t> plain, with_guard;
  make_surface_detector<2>(method_preset(Method::Smps), t.disc.kernels(), Tank::kSpacing)
      ->detect({t.disc.pairs(), t.disc.kernels().density, t.ps.kind, n}, plain);
  make_surface_detector<2>(guarded, t.disc.kernels(), Tank::kSpacing)
      ->detect({t.disc.pairs(), t.disc.kernels().density, t.ps.kind, n}, with_guard);
  EXPECT_EQ(plain, with_guard);
}

TEST(CompressedInterior, LeavesASurfaceWithFullNeighbourhoodsToItsRule) {
  // On the tank's lattice, with its own number densities and with every one
  // raised above n0 as if squeezed: every fluid particle has at least 8 of
  // the lattice's 12 neighbours, no fragment, so the rule's flags (the top
  // row among them) stand.
  NumericsConfig plain = method_preset(Method::SmpsPlus);
  plain.surface_compressed_interior = false;
  NumericsConfig kept = plain;
  kept.surface_compressed_interior = true;
  Tank t(plain);
  std::vector<double> n;
  number_density(t.disc.pairs(), t.disc.kernels().density, n);
  for (const double squeeze : {0.0, 1.01}) {
    if (squeeze > 0.0) n.assign(t.ps.size(), squeeze * t.disc.kernels().ref_density.n0);
    std::vector<std::uint8_t> rule, with_option;
    const SurfaceInput<2> in{t.disc.pairs(), t.disc.kernels().density, t.ps.kind, n};
    make_surface_detector<2>(plain, t.disc.kernels(), Tank::kSpacing)->detect(in, rule);
    make_surface_detector<2>(kept, t.disc.kernels(), Tank::kSpacing)->detect(in, with_option);
    std::size_t top = 0;
    for (std::size_t i = 0; i < t.ps.size(); ++i) top += t.top_row(i) && rule[i];
    EXPECT_GT(top, 0u);
    EXPECT_EQ(rule, with_option) << "n* = " << (squeeze > 0.0 ? "1.01 n0" : "the lattice's");
  }
}

TEST(CompressedInterior, KeepsASqueezedFragmentInTheEquation) {
  // The squeezed spray pair has n* above n0 (w = 2.1 / 0.276 - 1 = 6.6 from
  // its partner alone, n0 = 6.5) and 2 neighbours: the guard flags it, the
  // option keeps it in the equation; the third particle, n* < n0, stays on
  // the surface.
  NumericsConfig num = method_preset(Method::SmpsPlus);
  num.surface_compressed_interior = false;
  const Cluster plain(num, kSqueezedSpray);
  num.surface_compressed_interior = true;
  const Cluster kept(num, kSqueezedSpray);
  const double n0 = kept.kernels.ref_density.n0;
  ASSERT_GT(kept.n[0], n0);
  ASSERT_GT(kept.n[1], n0);
  ASSERT_LT(kept.n[2], n0);
  EXPECT_EQ(plain.surface(), (std::vector<std::uint8_t>{1, 1, 1}));
  EXPECT_EQ(kept.surface(), (std::vector<std::uint8_t>{0, 0, 1}));
}
