// The fast drop impact (droplet_splash: D0 = 1 cm, 2 m/s, Re = 200), run
// with SMPS to t* = t V / D0 = 3: the impact that squeezes particle pairs
// hardest of the shipped scenes.
#include <gtest/gtest.h>

#include "scene_run.hpp"

using namespace smps;

TEST(DropletSplash, SmpsRunsToTheEndWithoutClustering) {
  double closest = 1e9;
  physics::StepCheck<2> check = [&](const Simulation<2>& sim) { closest = std::min(closest, sim.min_pair_distance()); };
  const auto r = physics::run_scene("droplet_splash.pbtxt", {"numerics.method=SMPS"}, check);
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;
  // Volume: particles are neither created nor destroyed.
  EXPECT_EQ(r.final_state.count(ParticleKind::Fluid), r.initial.count(ParticleKind::Fluid));
  // No clustering: the collision model parts pairs closer than 0.5 l0 (its
  // collision_distance), so within one step a pair can close by at most
  // dt * (relative speed) <= 2 C l0 = 0.4 l0 (Courant C = 0.2) below that;
  // a pair closer than 0.1 l0 means the scheme let particles collapse.
  EXPECT_GT(closest, 0.1);
  // The drop spreads: by t* = 3 it is wider than it started.
  const auto width = r.column("D_over_D0");
  EXPECT_NEAR(width.front(), 1.0, 0.05);  // 40 particles across: +-l0/D0 = 2.5 %
  EXPECT_GT(width.back(), 1.0);
  std::printf("SMPS droplet: closest pair %.3f l0, D/D0(t*=3) = %.2f\n", closest, width.back());
}

// The stress suite's hardest drop (bench/smpsbench/stress_cases.py): 16 m/s,
// eight times the scene's speed, D0 / l0 = 30, to t* = 3, with the collision
// model off. The recommended preset alone brings a pair of the sheet it
// ejects along the plate within 0.1 l0 (both particles on the free surface
// at p = 0); with surface_compressed_interior the squeezed fragment stays in
// the pressure equation, which parts it. Asserted at every step: no pair
// closer than 0.1 l0 (there the rational kernel's weight, 2.1 / 0.1 - 1 = 20,
// outweighs a whole lattice neighbourhood, n0 = 6.5). At every output: the
// kinetic energy within 1.2 KE(0), the stress suite's blow-up criterion (the
// physical gain is at most g D0 / V^2 = 0.04 % of KE(0), the drop's fall
// through its own height); and no particle removed.
TEST(DropletSplash, CompressedInteriorPartsTheSheetAt16MsWithoutTheCollisionModel) {
  double closest = 1e9;
  physics::StepCheck<2> check = [&](const Simulation<2>& sim) { closest = std::min(closest, sim.min_pair_distance()); };
  const auto r = physics::run_scene("droplet_splash.pbtxt",
                                    {"numerics.method=SMPS_PLUS", "numerics.surface_compressed_interior=true",
                                     "numerics.collision=false", "spacing=0.0003333333333",
                                     "fluid[0].velocity.uniform.y=-16", "output.diagnostics[0].reference_speed=16",
                                     "output.diagnostics[1].reference_speed=16", "output.end_time=0.001875",
                                     "output.output_interval=3.125e-05"},
                                    check);
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;
  EXPECT_EQ(r.summary.removed, 0u);
  const auto ke = r.column("kinetic_energy");
  ASSERT_GT(ke.size(), 50u);
  double ke_ratio = 0.0;
  for (double k : ke) ke_ratio = std::max(ke_ratio, k / ke.front());
  std::printf("SMPS_PLUS + compressed interior, 16 m/s, no collision model: closest pair %.3f l0, KE max %.3f KE(0)\n",
              closest, ke_ratio);
  EXPECT_GT(closest, 0.1);
  EXPECT_LE(ke_ratio, 1.2);
}
