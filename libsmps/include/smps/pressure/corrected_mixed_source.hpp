#pragma once
// The mixed source of Tanaka and Masunaga (2010, J. Comput. Phys. 229,
// 4279-4290) with the first-order corrected divergence
// (operators/corrected_divergence.hpp):
//   b_i = -(rho / dt) <div u*>_i + gamma (rho / dt^2) e_i,
//   e_i = (n^k_i - n0) / n0.
// The corrected divergence is exact for a linear velocity on any particle
// distribution, so a strained lattice (a linear flow) no longer reads as
// compression: the standard divergence turns that strain into a source of
// the same order as the true one.
// The density term acts on both signs, as Tanaka and Masunaga write it.
// Clamped to compression (e_i = max(0, .), as implicit incompressible SPH
// clamps it: Ihmsen et al. 2014), it switches on and off at once for a whole
// row of a lattice at rest, whose particles share one state. In the tank at
// rest (H/20, gamma 0.05, DISTRIBUTION surface rule) the pressure then fell
// to a third of hydrostatic in one step and overshot to 1.6 times in the
// next, every few steps; in bench/techniques.py's +mixed-corrected column
// (H/40) the RMS pressure error was 0.198 of rho g H clamped, 0.0099
// two-sided.
#include "smps/pressure/ppe_source.hpp"

namespace smps {

template <int Dim>
class CorrectedMixedSource final : public PpeSourceTerm<Dim> {
 public:
  // n0: of the density kernel (the density term); laplacian_n0: of the
  // Laplacian kernel, whose support the divergence uses (its fallback).
  CorrectedMixedSource(double gamma, double n0, const Kernel& laplacian, double laplacian_n0, double min_det_ratio)
      : gamma_(gamma), n0_(n0), laplacian_n0_(laplacian_n0), min_det_ratio_(min_det_ratio), laplacian_(laplacian) {}
  void evaluate(const SourceInput<Dim>& in, std::vector<double>& source) override;
  const char* name() const override { return "MIXED_CORRECTED"; }
  bool needs_start_state() const override { return true; }

 private:
  double gamma_, n0_, laplacian_n0_, min_det_ratio_;
  Kernel laplacian_;
  std::vector<double> divergence_;  // work array, reused
};

extern template class CorrectedMixedSource<2>;
extern template class CorrectedMixedSource<3>;

}  // namespace smps
