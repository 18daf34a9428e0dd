#pragma once
// The SMPS pressure gradient (paper eqs. 4-6, docs/ARCHITECTURE.md):
//   <grad p>_i = L_i^-1 sum_j (p_j - p_ref) r_ij w_ij / n_j,
//   L_i = sum_j r_ij r_ij^T w_ij / n_j,
// with n_j the volume density of j (self term included), over fluid and wall
// neighbours. Where L_i is near singular (one-sided or sparse
// neighbourhoods: free surface, spray), det(L)/(tr L/d)^d falls below a
// threshold and the particle falls back to d / tr(L) in place of L^-1, or to
// the standard MPS gradient.
#include "smps/operators/mps_gradient.hpp"

namespace smps {

struct SymmetricGradientOptions {
  PressureReference reference = PressureReference::Minimum;
  GradientFallback fallback = GradientFallback::Scalar;
  double min_det_ratio = 0.2;  // det(L) / (trace(L)/d)^d below this falls back
  double self_value = 0.0;     // w(0) of the gradient kernel, the self term of n_j
  double lattice_volume_density = 1.0;  // n0 + w(0) of the gradient kernel (dummies)
};

template <int Dim>
class SymmetricGradient final : public PressureGradient<Dim> {
 public:
  // kernel: the gradient kernel; fallback: the MPS gradient used where L_i
  // is near singular and the options ask for FALLBACK_MPS.
  SymmetricGradient(const Kernel& kernel, SymmetricGradientOptions options, MpsGradient<Dim> fallback);

  std::size_t evaluate(const GradientInput<Dim>& in, std::vector<Vec<Dim>>& grad) override;
  const char* name() const override { return "GRADIENT_SYMMETRIC"; }

 private:
  Kernel kernel_;
  SymmetricGradientOptions options_;
  MpsGradient<Dim> fallback_;
  std::vector<double> volume_n_;  // work array, reused
};

extern template class SymmetricGradient<2>;
extern template class SymmetricGradient<3>;

}  // namespace smps
