// The pressure gradients on regular and randomly perturbed lattices.
#include <gtest/gtest.h>

#include <algorithm>

#include "particle_block.hpp"
#include "smps/operators/mps_gradient.hpp"
#include "smps/operators/symmetric_gradient.hpp"

using namespace smps;
using smps::testing::Block;
using smps::testing::linear_field;

TEST(SymmetricGradient, ExactForLinearFieldsWithOwnPressure) {
  // With p_i as the reference the sum equals L_i grad p exactly, so the
  // error is rounding in solving a 2x2 system: ~1e-15 cond(L) |grad p|.
  // cond(L) < 1/min_det_ratio = 5 where it does not fall back; 1e-11 is
  // far above the rounding and far below any discretisation error.
  for (double jitter : {0.0, 0.25}) {
    Block b(24, jitter);
    const Vec<2> g(3.0, -2.0);
    const auto p = linear_field(b.ps, g, 10.0);
    // Where L_i is near singular the two fallbacks give different values;
    // everywhere else both give the symmetric form, which must be exact.
    SymmetricGradientOptions opt;
    opt.reference = PressureReference::Own;
    opt.self_value = b.gradient.self_value();
    const MpsGradient<2> mps(b.density, 1.0, PressureReference::Own);
    opt.fallback = GradientFallback::Scalar;
    SymmetricGradient<2> scalar_fallback(b.gradient, opt, mps);
    opt.fallback = GradientFallback::Mps;
    SymmetricGradient<2> mps_fallback(b.gradient, opt, mps);
    const GradientInput<2> in{b.pairs(), b.ps.kind, p, b.all};
    std::vector<Vec<2>> grad, other;
    const std::size_t fallbacks = scalar_fallback.evaluate(in, grad);
    EXPECT_EQ(mps_fallback.evaluate(in, other), fallbacks);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (grad[i] != other[i]) continue;
      EXPECT_NEAR((grad[i] - g).norm(), 0.0, 1e-11 * g.norm()) << "particle " << i << " jitter " << jitter;
      ++checked;
    }
    // Only corner particles may fall back; the rest must be checked.
    EXPECT_GT(checked, b.ps.size() * 9 / 10);
  }
}

TEST(MpsGradient, ExactOnRegularLatticeInteriorOnly) {
  // On the perfect square lattice the MPS sum reproduces a linear gradient
  // in the interior (the lattice is symmetric); under a 0.25 l0 jitter it
  // does not. The test records the size of that error: it must exceed 5 %
  // (an O(jitter) error, measured about 15-30 %), while the symmetric
  // gradient above stays exact on the same particles.
  const Vec<2> g(3.0, -2.0);
  Kernel rational(KernelType::Rational, 2.1, 2);
  const double n0 = lattice_reference(rational, 1.0, 2).n0;
  for (double jitter : {0.0, 0.25}) {
    Block b(24, jitter);
    const auto p = linear_field(b.ps, g, 10.0);
    std::vector<Vec<2>> grad;
    MpsGradient<2>(rational, n0, PressureReference::Own).evaluate({b.pairs(), b.ps.kind, p, b.all}, grad);
    double worst = 0.0, sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!b.interior(i, 24, 3.0)) continue;
      const double e = (grad[i] - g).norm() / g.norm();
      worst = std::max(worst, e);
      sum += e;
      ++count;
    }
    if (jitter == 0.0) {
      EXPECT_LT(worst, 1e-12);
    } else {
      EXPECT_GT(worst, 0.05) << "MPS gradient unexpectedly exact on a perturbed lattice";
      RecordProperty("mps_gradient_mean_relative_error", std::to_string(sum / count));
      RecordProperty("mps_gradient_max_relative_error", std::to_string(worst));
      std::printf("MPS gradient relative error on a 0.25 l0 jitter: mean %.3f, max %.3f\n", sum / count, worst);
    }
  }
}


namespace {
// Both references on a block whose outer ring is free surface (p = 0) and
// whose inside carries p = s * (distance to the nearest edge): tension for
// s < 0, compression for s > 0.
struct SurfaceBlock {
  static constexpr int kN = 24;
  Block b{kN, 0.0};
  std::vector<std::uint8_t> surface;
  std::vector<double> p;
  explicit SurfaceBlock(double s) : surface(b.ps.size()), p(b.ps.size()) {
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      const auto& x = b.ps.position[i];
      const double depth = std::min({x[0], x[1], kN - 1 - x[0], kN - 1 - x[1]});
      surface[i] = depth < 0.5;
      p[i] = s * depth;
    }
  }
  std::vector<Vec<2>> gradient(PressureReference reference) const {
    SymmetricGradientOptions opt;
    opt.reference = reference;
    opt.self_value = b.gradient.self_value();
    SymmetricGradient<2> grad(b.gradient, opt, MpsGradient<2>(b.density, 1.0, reference));
    GradientInput<2> in{b.pairs(), b.ps.kind, p, b.all};
    in.free_surface = &surface;
    std::vector<Vec<2>> out;
    grad.evaluate(in, out);
    return out;
  }
};
}  // namespace

TEST(SymmetricGradient, MinimumInteriorTakesOwnPressureOnTheSurfaceOnly) {
  const SurfaceBlock t(-10.0);
  const auto minimum = t.gradient(PressureReference::Minimum);
  const auto own = t.gradient(PressureReference::Own);
  const auto mixed = t.gradient(PressureReference::MinimumInterior);
  for (std::size_t i = 0; i < minimum.size(); ++i)
    EXPECT_EQ(mixed[i], t.surface[i] ? own[i] : minimum[i]) << "particle " << i;
  // At the middle of the bottom edge p rises from -10 l0 deep inside to 0 on
  // the surface: the gradient points out of the fluid (-y), the way the
  // exact field's does. The minimum reference turns it into the fluid, the
  // net outward push that flings a patch under tension apart.
  std::size_t edge = 0;
  for (std::size_t i = 0; i < t.p.size(); ++i)
    if (t.b.ps.position[i] == Vec<2>(SurfaceBlock::kN / 2, 0.0)) edge = i;
  EXPECT_LT(mixed[edge][1], 0.0);
  EXPECT_GT(minimum[edge][1], 0.0);
}

TEST(SymmetricGradient, MinimumInteriorIsTheMinimumWhilePressureIsNotNegative) {
  // On the surface p_i = 0 is then the minimum itself: every value the same.
  const SurfaceBlock t(10.0);
  EXPECT_EQ(t.gradient(PressureReference::MinimumInterior), t.gradient(PressureReference::Minimum));
}
