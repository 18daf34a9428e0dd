// The mirrored wall velocity (numerics.wall_velocity = WALL_VELOCITY_MIRRORED):
// what the viscous term sees at the walls of a tank of water.
#include <gtest/gtest.h>

#include "smps/operators/mirrored_wall_velocity.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {

// Whether wall particle i has a fluid neighbour within the viscous term's
// (the Laplacian's) support.
bool wet(const Tank& t, std::size_t i) {
  const auto pairs = t.disc.pairs();
  const auto& list = pairs.list();
  for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
    if (t.ps.kind[list.indices()[k]] == ParticleKind::Fluid && pairs.weight(t.disc.kernels().laplacian, i, k) > 0.0)
      return true;
  return false;
}

}  // namespace

TEST(MirroredWallVelocity, FluidSlidingOverAWallAtRestSeesItsMirror) {
  // A plug flow U over walls at rest: the Shepard average of the fluid beside
  // any wet wall particle is U whatever the weights, so the mirror 2 * 0 - U
  // is -U to rounding (|U| = 1 m/s, sums of ~20 terms: 1e-14). Dry wall
  // particles (above the water) and dummies keep their velocity, 0; the
  // fluid keeps U.
  Tank t;
  const Vec<2> U(1.0, -0.25);
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.ps.kind[i] == ParticleKind::Fluid) t.ps.velocity[i] = U;
  std::vector<Vec<2>> out;
  mirrored_wall_velocity(t.disc.pairs(), t.disc.kernels().laplacian, t.ps.kind, t.ps.velocity, out);
  std::size_t wet_walls = 0, dry_walls = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] == ParticleKind::Fluid) {
      EXPECT_EQ(out[i], U);
    } else if (t.ps.kind[i] == ParticleKind::Wall && wet(t, i)) {
      EXPECT_LT((out[i] + U).norm(), 1e-12) << "wall particle " << i;
      ++wet_walls;
    } else {
      EXPECT_EQ(out[i], Vec<2>::Zero()) << "particle " << i;
      if (t.ps.kind[i] == ParticleKind::Wall) ++dry_walls;
    }
  }
  EXPECT_GT(wet_walls, 0u);
  EXPECT_GT(dry_walls, 0u);  // the tank's walls rise 0.05 m above the water
}

TEST(MirroredWallVelocity, FluidMovingWithItsWallFeelsNoShear) {
  // Walls and fluid all moving at V: the mirror 2 V - V is V, so the viscous
  // term sees a uniform field and gives no force (Galilean invariance).
  Tank t;
  const Vec<2> V(0.3, 0.1);
  for (std::size_t i = 0; i < t.ps.size(); ++i) t.ps.velocity[i] = V;
  std::vector<Vec<2>> out;
  mirrored_wall_velocity(t.disc.pairs(), t.disc.kernels().laplacian, t.ps.kind, t.ps.velocity, out);
  for (std::size_t i = 0; i < t.ps.size(); ++i) EXPECT_LT((out[i] - V).norm(), 1e-12) << "particle " << i;
}

TEST(MirroredWallVelocity, ShearAlongTheFloorIsMirroredToTheOtherSide) {
  // A shear u = S y along the floor (no slip on the wet face y = 0): a wet
  // floor particle (y < 0) carries -S <y_f>, the mirror of the fluid beside
  // it, so the velocity changes sign across the floor, as the no-slip
  // condition on the wet face wants; the prescribed wall velocity would hold
  // it at 0. The Shepard average of heights of fluid particles lies strictly
  // between the lowest row's (l0/2) and the support's top (y_w + 3.1 l0).
  Tank t;
  const double S = 2.0, l0 = Tank::kSpacing;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.ps.kind[i] == ParticleKind::Fluid) t.ps.velocity[i] = Vec<2>(S * t.ps.position[i][1], 0.0);
  std::vector<Vec<2>> out;
  mirrored_wall_velocity(t.disc.pairs(), t.disc.kernels().laplacian, t.ps.kind, t.ps.velocity, out);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    const Vec<2>& x = t.ps.position[i];
    if (t.ps.kind[i] != ParticleKind::Wall || x[1] > 0.0 || x[0] < 4 * l0 || x[0] > Tank::kWidth - 4 * l0) continue;
    if (!wet(t, i)) continue;
    EXPECT_LT(out[i][0], -S * 0.5 * l0 + 1e-12) << "floor particle at y = " << x[1];
    EXPECT_GT(out[i][0], -S * (x[1] + 3.1 * l0) - 1e-12) << "floor particle at y = " << x[1];
    EXPECT_DOUBLE_EQ(out[i][1], 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}
