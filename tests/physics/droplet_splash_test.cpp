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
