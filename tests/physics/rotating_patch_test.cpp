// Colagrossi's rotating square patch (scenes/rotating_patch.pbtxt) with its
// negative pressure kept: inviscid, without gravity and with a free surface
// all round, so its exact kinetic energy is constant. The pressure that holds
// the patch together is negative throughout; a method that cannot carry that
// tension lets the corners fly off, or clusters the particles and heats them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scene_run.hpp"

namespace smps {
namespace {

// The recommended preset keeps the kinetic energy within 5 % of KE(0) at every
// output to t = 5 s (the project's stability target for this case). For
// scale: 5 % of KE is what a 2.5 % error in the mean angular speed gives, and
// the patch turns through 5 rad in that time.
TEST(RotatingPatch, SmpsPlusKeepsItsKineticEnergyUnderTensionTo5s) {
  const auto r = physics::run_scene<2>("rotating_patch.pbtxt",
                                       {"numerics.method=SMPS_PLUS", "numerics.clip_negative_pressure=false",
                                        "output.end_time=5", "output.output_interval=0.01"});
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;
  EXPECT_EQ(r.summary.removed, 0u);
  const auto t = r.column("time");
  const auto ke = r.column("kinetic_energy");
  ASSERT_EQ(t.size(), 501u);
  ASSERT_GT(ke.front(), 0.0);
  double worst = 0.0, worst_t = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double drift = std::abs(ke[k] / ke.front() - 1.0);
    if (!(drift <= worst)) {
      worst = drift;
      worst_t = t[k];
    }
  }
  std::printf("SMPS_PLUS rotating patch, negative pressure kept: largest |KE/KE(0) - 1| %.4f at t = %.2f s\n",
              worst, worst_t);
  EXPECT_LE(worst, 0.05) << "at t = " << worst_t << " s";
}

}  // namespace
}  // namespace smps
