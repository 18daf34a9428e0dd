// Hydrostatic tank in 3D (scenes/hydrostatic_3d.pbtxt: 0.2 m of water at rest
// in a 0.2 m x 0.2 m tank, gravity along -z): the same checks as the 2D tank,
// through the same dimension-generic code. The pressure must follow
// rho g (H - z), the water must stay in the tank and at rest.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_run.hpp"

using namespace smps;

namespace {
constexpr double H = 0.2, W = 0.2, l0 = H / 15;

double centroid_height(const ParticleSet<3>& ps) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) {
      s += ps.position[i][2];
      ++n;
    }
  return s / static_cast<double>(n);
}

void check_tank(const char* method) {
  bool through_wall = false;
  physics::StepCheck<3> check = [&](const Simulation<3>& sim) {
    const auto& ps = sim.particles();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      const auto& x = ps.position[i];
      if (x[0] < 0.0 || x[0] > W || x[1] < 0.0 || x[1] > W || x[2] < 0.0) through_wall = true;
    }
  };
  const auto r = physics::run_scene<3>("hydrostatic_3d.pbtxt",
                                       {std::string("numerics.method=") + method, "output.end_time=0.5",
                                        "numerics.solver=PCG"},
                                       check);
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;
  ASSERT_EQ(r.initial.count(ParticleKind::Fluid), 15u * 15u * 15u);
  EXPECT_FALSE(through_wall);

  // As in 2D: p = 0 sits on the surface particles, whose centres lie l0/2
  // below H, and the discrete surface can be off by up to one more l0/2, so
  // the profile may be offset by up to rho g l0: l0/H of rho g H. Time-mean
  // RMS error over the outputs after the first 0.1 s.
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
  std::printf("%s 3D: time-mean RMS pressure error %.4f of rho g H (bound l0/H = %.4f)\n", method, mean, l0 / H);
  EXPECT_LT(mean, l0 / H) << method;

  // At rest: the surface test tolerates number-density deviations up to
  // 1 - beta = 3 %; a uniform 3 % compression would lower the centroid by
  // 0.03 H / 2.
  const double drop = centroid_height(r.initial) - centroid_height(r.final_state);
  EXPECT_LT(std::abs(drop), 0.03 * H / 2) << method << ": centroid moved " << drop << " m";
}
}  // namespace

TEST(Hydrostatic3d, Smps) { check_tank("SMPS"); }
TEST(Hydrostatic3d, Mps) { check_tank("MPS"); }
