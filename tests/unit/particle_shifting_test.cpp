// Fickian shifting on the tank's lattice, with every fluid particle moving
// at the same velocity: the lattice is the same in the frame that moves with
// it, so only a frame-independent shift (SHIFTING_FICKIAN_MEAN_FRAME) leaves
// it alone; SHIFTING_FICKIAN's |u| moves the particles at the walls and the
// surface, where grad C does not vanish.
#include <gtest/gtest.h>

#include "smps/step/particle_shifting.hpp"
#include "tank_fixture.hpp"

using namespace smps;
using smps::testing::Tank;

namespace {

double largest_shift_of_uniform_motion(Shifting rule, const Vec<2>& velocity) {
  NumericsConfig num = method_preset(Method::Smps);
  num.shifting = rule;
  num.shifting_coefficient = 10.0;
  Tank t(num);
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    if (t.ps.kind[i] == ParticleKind::Fluid) t.ps.velocity[i] = velocity;
  const ParticleSet<2> before = t.ps;
  ParticleShifting<2> shifting(num, Tank::kSpacing);
  shifting.apply(t.ps, t.disc, 1e-3);
  double largest = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i)
    largest = std::max(largest, (t.ps.position[i] - before.position[i]).norm());
  return largest;
}

}  // namespace

TEST(ParticleShifting, AbsoluteSpeedShiftsAUniformMotion) {
  EXPECT_GT(largest_shift_of_uniform_motion(Shifting::Fickian, Vec<2>(0.0, -2.0)), 1e-3 * Tank::kSpacing);
}

TEST(ParticleShifting, MeanFrameLeavesAUniformMotionAlone) {
  EXPECT_EQ(largest_shift_of_uniform_motion(Shifting::FickianMeanFrame, Vec<2>(0.0, -2.0)), 0.0);
}
