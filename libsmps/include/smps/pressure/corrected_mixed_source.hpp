#pragma once
// The mixed source of Tanaka and Masunaga (2010, J. Comput. Phys. 229,
// 4279-4290) with the first-order corrected divergence
// (operators/corrected_divergence.hpp):
//   b_i = -(rho / dt) <div u*>_i + gamma (rho / dt^2) e_i,
//   e_i = max(0, (n^k_i - n0) / n0).
// The corrected divergence is exact for a linear velocity on any particle
// distribution, so a strained lattice (a linear flow) no longer reads as
// compression: the standard divergence turns that strain into a source of
// the same order as the true one.
// The clamp to compression keeps the density term from acting on the deficit of
// number density that a truncated kernel gives every particle within re of
// a free surface (about 0.8 % of n0 in the second row of a flat surface at
// rest: gamma 0.05 at dt = 1 ms, l0 = 0.0125 m turns it into a source of
// 4e5 Pa/m^2, half the rho g / l0 a hydrostatic column carries), as
// implicit incompressible SPH clamps the density error of the free surface
// to compression (Ihmsen, Cornelis, Solenthaler, Horvath and Teschner 2014,
// IEEE Trans. Vis. Comput. Graph. 20, 426-435).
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
