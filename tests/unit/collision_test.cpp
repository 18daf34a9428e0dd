// The collision model on a block of fluid in a linear flow u = G x whose
// rows are closer than the collision distance: the relative model stops
// every approaching pair, the non-affine model none; a pair that closes in
// faster than the flow is stopped by both, and momentum is kept.
#include <gtest/gtest.h>

#include "particle_block.hpp"
#include "smps/step/collision.hpp"

using namespace smps;
using smps::testing::Block;

namespace {

constexpr int kSide = 9;
constexpr double kDistance = 1.2, kRestitution = 0.2, kDt = 1e-3;
// Strain with some rotation: neither symmetric nor divergence-free.
const Eigen::Matrix2d kG = (Eigen::Matrix2d() << -1.0, 0.3, 0.1, 0.5).finished();

Block strained_block() {
  Block b(kSide, 0.05);
  for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.velocity[i] = kG * b.ps.position[i];
  return b;
}

Vec<2> momentum(const ParticleSet<2>& ps) {
  Vec<2> m = Vec<2>::Zero();
  for (const auto& u : ps.velocity) m += u;
  return m;
}

double largest_change(const ParticleSet<2>& before, const ParticleSet<2>& after) {
  double d = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) d = std::max(d, (after.velocity[i] - before.velocity[i]).norm());
  return d;
}

// The collision model applied once to the block, the gradient over the density kernel (2.1 l0).
void collide(Block& b, CollisionVelocity velocity) {
  Collision<2> c;
  c.configure(velocity);
  c.apply(b.ps, b.pairs(), b.density, kDistance, kRestitution, kDt);
}

std::size_t centre_particle(const Block& b) {
  std::size_t c = 0;
  const Vec<2> mid(0.5 * (kSide - 1), 0.5 * (kSide - 1));
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if ((b.ps.position[i] - mid).norm() < (b.ps.position[c] - mid).norm()) c = i;
  return c;
}

}  // namespace

TEST(Collision, RelativeModelStopsTheRowsOfALinearFlow) {
  Block b = strained_block();
  const ParticleSet<2> before = b.ps;
  collide(b, CollisionVelocity::Relative);
  EXPECT_GT(largest_change(before, b.ps), 0.1);  // approach speeds are |G| l0 ~ 1
  EXPECT_NEAR((momentum(b.ps) - momentum(before)).norm(), 0.0, 1e-12);
}

TEST(Collision, NonAffineModelLeavesALinearFlowAlone) {
  Block b = strained_block();
  const ParticleSet<2> before = b.ps;
  collide(b, CollisionVelocity::NonAffine);
  // G is exact for a linear field: what is left is rounding.
  EXPECT_LT(largest_change(before, b.ps), 1e-12);
}

TEST(Collision, NonAffineModelStopsAPairThatClosesInFasterThanTheFlow) {
  Block b = strained_block();
  const std::size_t i = centre_particle(b);
  std::size_t j = i;
  for (std::size_t k = 0; k < b.ps.size(); ++k) {
    const double d = (b.ps.position[k] - b.ps.position[i]).norm();
    if (k != i && (j == i || d < (b.ps.position[j] - b.ps.position[i]).norm())) j = k;
  }
  const Vec<2> towards = (b.ps.position[j] - b.ps.position[i]).normalized();
  constexpr double kExtra = 0.5;  // m/s towards j, on top of the flow
  b.ps.velocity[i] += kExtra * towards;
  const ParticleSet<2> before = b.ps;
  collide(b, CollisionVelocity::NonAffine);
  // The extra approach is mostly taken away from i (the gradients around i
  // see part of it as flow, so not all of it), and momentum is kept.
  const double after = (b.ps.velocity[i] - before.velocity[i]).dot(towards);
  EXPECT_LT(after, -0.25 * kExtra);
  EXPECT_NEAR((momentum(b.ps) - momentum(before)).norm(), 0.0, 1e-12);
}
