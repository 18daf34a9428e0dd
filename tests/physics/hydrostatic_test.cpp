// Hydrostatic tank (0.5 m of water at rest in a 0.5 m wide tank): the
// pressure must follow rho g (H - y), the water must stay at rest, and no
// particle may pass through a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_run.hpp"

using namespace smps;

namespace {
constexpr double H = 0.5, W = 0.5, l0 = 0.0125;

double centroid_height(const ParticleSet<2>& ps) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) {
      s += ps.position[i][1];
      ++n;
    }
  return s / static_cast<double>(n);
}

void check_tank(const char* method) {
  bool through_wall = false;
  physics::StepCheck<2> check = [&](const Simulation<2>& sim) {
    const auto& ps = sim.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == ParticleKind::Fluid &&
          (ps.position[i][0] < 0.0 || ps.position[i][0] > W || ps.position[i][1] < 0.0))
        through_wall = true;
  };
  const auto r = physics::run_scene("hydrostatic.pbtxt",
                                    {std::string("numerics.method=") + method, "output.end_time=0.5",
                                     "numerics.solver=PCG"},
                                    check);
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;

  // No particle through a wall: fluid centres stay inside the tank's inner box.
  EXPECT_FALSE(through_wall);

  // Pressure: the Dirichlet condition p = 0 sits on the surface particles,
  // whose centres lie l0/2 below H, and the discrete surface can be off by
  // up to one more l0/2; so the profile may be offset by up to rho g l0,
  // i.e. l0/H of rho g H. The test holds the time-mean RMS error (outputs
  // after the first 0.1 s, when the pressure has built up) to that bound.
  const auto t = r.column("time");
  const auto rms = r.column("pressure_rms_error");
  double mean = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 0.1) {
      mean += rms[k];
      ++count;
    }
  mean /= count;
  std::printf("%s: time-mean RMS pressure error %.4f of rho g H (bound l0/H = %.4f)\n", method, mean, l0 / H);
  EXPECT_LT(mean, l0 / H) << method;

  // At rest: a water column that neither moves nor compresses keeps its
  // centroid. The scheme tolerates number-density deviations up to
  // 1 - beta = 3 % before a particle counts as surface; a uniform 3 %
  // compression would lower the centroid by 0.03 H / 2.
  const double drop = centroid_height(r.initial) - centroid_height(r.final_state);
  EXPECT_LT(std::abs(drop), 0.03 * H / 2) << method << ": centroid moved " << drop << " m";
}
}  // namespace

TEST(Hydrostatic, Smps) { check_tank("SMPS"); }
TEST(Hydrostatic, Mps) { check_tank("MPS"); }
