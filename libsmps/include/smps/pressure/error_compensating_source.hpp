#pragma once
// The error-compensating source (ECS) of Khayyer and Gotoh (2011), on the
// MPS divergence (exact for a linear velocity on the lattice, which the
// kernel-derivative form of their HS term is not):
//   b_i = -(rho / dt) div u*_i
//         - alpha1_i (rho / dt) div u^k_i
//         + alpha2_i (rho / dt^2) (n^k_i - n0) / n0,
//   alpha1_i = |(n^k_i - n0) / n0|,   alpha2_i = |dt div u^k_i|.
// Both coefficients vanish for a regular lattice at rest, so the density
// error is corrected in proportion to how wrong it is and how fast it
// changes, with no constant to tune.
#include "smps/pressure/ppe_source.hpp"

namespace smps {

template <int Dim>
class ErrorCompensatingSource final : public PpeSourceTerm<Dim> {
 public:
  // density: the kernel of the divergence; n0: its lattice reference.
  // n0: the density kernel's, for the divergence; density_n0: the source
  // density kernel's, for the density deviation.
  ErrorCompensatingSource(double n0, const Kernel& density, double density_n0)
      : n0_(n0), density_n0_(density_n0), kernel_(density) {}
  void evaluate(const SourceInput<Dim>& in, std::vector<double>& source) override;
  const char* name() const override { return "ERROR_COMPENSATING"; }
  bool needs_start_state() const override { return true; }

 private:
  double n0_, density_n0_;
  Kernel kernel_;
  std::vector<double> divergence_;  // work array, reused
};

extern template class ErrorCompensatingSource<2>;
extern template class ErrorCompensatingSource<3>;

}  // namespace smps
