// Monaghan's elliptical drop (R = 1, A0 = 100 1/s, inviscid, no gravity):
// the semi-major axis b(t) against the exact solution of
//   dA/dt = A^2 (a^4 - R^4) / (a^4 + R^4),  da/dt = -a A,  b = R^2 / a.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_run.hpp"

using namespace smps;

namespace {
// RK4 with 1e-7 s steps: error ~ (dt A)^4 ~ 1e-20, far below anything tested.
double exact_semi_major(double t_end, double R = 1.0, double A0 = 100.0) {
  double A = A0, a = R;
  const int n = static_cast<int>(std::ceil(t_end / 1e-7));
  const double dt = t_end / n;
  auto f = [&](double A_, double a_, double& dA, double& da) {
    const double a4 = std::pow(a_, 4), R4 = std::pow(R, 4);
    dA = A_ * A_ * (a4 - R4) / (a4 + R4);
    da = -a_ * A_;
  };
  for (int i = 0; i < n; ++i) {
    double k1A, k1a, k2A, k2a, k3A, k3a, k4A, k4a;
    f(A, a, k1A, k1a);
    f(A + 0.5 * dt * k1A, a + 0.5 * dt * k1a, k2A, k2a);
    f(A + 0.5 * dt * k2A, a + 0.5 * dt * k2a, k3A, k3a);
    f(A + dt * k3A, a + dt * k3a, k4A, k4a);
    A += dt / 6 * (k1A + 2 * k2A + 2 * k3A + k4A);
    a += dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
  }
  return R * R / a;
}

void check_drop(const char* method) {
  const auto r = physics::run_scene("elliptic_drop.pbtxt", {std::string("numerics.method=") + method});
  ASSERT_EQ(r.summary.status, RunStatus::Completed) << r.summary.reason;
  const auto t = r.column("time");
  const auto b = r.column("semi_axis_y");
  const double l0 = 0.05;
  // Tolerance 2 l0: the tip is known only to +-l0/2 from particle centres
  // (the diagnostic adds l0/2), and the particle operators are first-order
  // consistent, so the shape carries an O(l0) discretisation error; we allow
  // l0/2 for the first and 1.5 l0 for the second.
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double exact = exact_semi_major(t[k]);
    EXPECT_NEAR(b[k], exact, 2.0 * l0) << method << " at t = " << t[k];
  }
  const double exact_end = exact_semi_major(t.back());
  std::printf("%s: b(%.4f) = %.4f, exact %.4f, error %.2f %%\n", method, t.back(), b.back(), exact_end,
              100.0 * (b.back() - exact_end) / exact_end);
}
}  // namespace

TEST(EllipticDrop, ExactSolutionIsRight) {
  // Area conservation a b = R^2 holds by construction; check the ODE itself
  // against the known value b(0.0076) ~ 1.94 (Monaghan 1994, fig. 5).
  EXPECT_NEAR(exact_semi_major(0.0076), 1.9445, 1e-3);
}
TEST(EllipticDrop, Smps) { check_drop("SMPS"); }
TEST(EllipticDrop, Mps) { check_drop("MPS"); }
