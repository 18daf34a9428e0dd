#pragma once
// The mixed source of Tanaka and Masunaga (2010): the velocity divergence
// keeps the pressure smooth, a small number-density term keeps the volume:
//   b_i = -(rho / dt) div u*_i + gamma (rho / dt^2) (n^k_i - n0) / n0,
// with n^k the number density at the start of the step (their choice: n*
// would count the predicted compression twice, since n* - n^k is about
// -dt n0 div u*).
#include "smps/pressure/ppe_source.hpp"

namespace smps {

template <int Dim>
class MixedDivergenceSource final : public PpeSourceTerm<Dim> {
 public:
  // density: the kernel of the divergence; n0: its lattice reference.
  // n0: the density kernel's, for the divergence; density_n0: the source
  // density kernel's, for the density term.
  MixedDivergenceSource(double gamma, double n0, const Kernel& density, double density_n0)
      : gamma_(gamma), n0_(n0), density_n0_(density_n0), kernel_(density) {}
  void evaluate(const SourceInput<Dim>& in, std::vector<double>& source) override;
  const char* name() const override { return "MIXED_DIVERGENCE"; }
  bool needs_start_state() const override { return true; }

 private:
  double gamma_, n0_, density_n0_;
  Kernel kernel_;
  std::vector<double> divergence_;  // work array, reused
};

extern template class MixedDivergenceSource<2>;
extern template class MixedDivergenceSource<3>;

}  // namespace smps
