// Fickian shifting on the tank's lattice, with every fluid particle moving
// at the same velocity: the lattice is the same in the frame that moves with
// it, so only a frame-independent shift (SHIFTING_FICKIAN_MEAN_FRAME) leaves
// it alone; SHIFTING_FICKIAN's |u| moves the particles at the walls and the
// surface, where grad C does not vanish.
// A linear flow on a jittered lattice: with shifting_velocity_correction a
// shifted particle takes the flow's velocity where it lands, since the
// least-squares gradient of a linear field is exact (to rounding).
#include <gtest/gtest.h>

#include <cmath>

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

// The tank's fluid jittered by up to 0.15 l0 (a fixed pattern), given
// u = A x, and shifted once; returns the largest |u_i - A x_i| after the
// shift over the fluid, and the largest shift through `largest_shift`.
double linear_flow_miss_after_shift(bool velocity_correction, double& largest_shift) {
  NumericsConfig num = method_preset(Method::Smps);
  num.shifting = Shifting::Fickian;
  num.shifting_coefficient = 10.0;
  num.shifting_velocity_correction = velocity_correction;
  Tank t(num);
  Eigen::Matrix2d a;
  a << 0.3, 1.0, -0.5, -0.3;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    const double phase = 2.399963 * static_cast<double>(i);  // golden angle: no two alike
    t.ps.position[i] += 0.15 * Tank::kSpacing * Vec<2>(std::cos(phase), std::sin(1.7 * phase));
    t.ps.velocity[i] = a * t.ps.position[i];
  }
  t.disc.refresh(t.ps, 0);
  t.disc.use_positions(t.ps.position);
  const ParticleSet<2> before = t.ps;
  ParticleShifting<2> shifting(num, Tank::kSpacing);
  shifting.apply(t.ps, t.disc, 0.05);
  double miss = 0.0;
  largest_shift = 0.0;
  for (std::size_t i = 0; i < t.ps.size(); ++i) {
    if (t.ps.kind[i] != ParticleKind::Fluid) continue;
    largest_shift = std::max(largest_shift, (t.ps.position[i] - before.position[i]).norm());
    miss = std::max(miss, (t.ps.velocity[i] - a * t.ps.position[i]).norm());
  }
  return miss;
}

}  // namespace

TEST(ParticleShifting, VelocityCorrectionKeepsALinearFlowExact) {
  double shift_plain = 0.0, shift_corrected = 0.0;
  const double plain = linear_flow_miss_after_shift(false, shift_plain);
  const double corrected = linear_flow_miss_after_shift(true, shift_corrected);
  // The shifts are the same either way, and large enough to matter: the
  // uncorrected miss is |A dr| for the largest dr, of order 0.1 l0 |A|.
  EXPECT_EQ(shift_plain, shift_corrected);
  ASSERT_GT(shift_plain, 0.05 * Tank::kSpacing);
  EXPECT_GT(plain, 0.01 * Tank::kSpacing);
  // Corrected: rounding only. The fit sums ~30 terms of size |A| l0 = 1e-2
  // m/s, each exact to 1e-16 relative: 1e-12 m/s leaves four decades.
  EXPECT_LT(corrected, 1e-12);
}

TEST(ParticleShifting, AbsoluteSpeedShiftsAUniformMotion) {
  EXPECT_GT(largest_shift_of_uniform_motion(Shifting::Fickian, Vec<2>(0.0, -2.0)), 1e-3 * Tank::kSpacing);
}

TEST(ParticleShifting, MeanFrameLeavesAUniformMotionAlone) {
  EXPECT_EQ(largest_shift_of_uniform_motion(Shifting::FickianMeanFrame, Vec<2>(0.0, -2.0)), 0.0);
}
