#pragma once
// The number density n^k and the velocity divergence div u^k at the start
// of a step, before the prediction moves anything: what the mixed and
// error-compensating PPE sources weigh the predicted state against. Computed
// only when the scene's source asks for it.
#include <vector>

#include "smps/step/discretisation.hpp"

namespace smps {

template <int Dim>
struct StartState {
  std::vector<double> number_density;  // n^k, source density kernel
  // n^k with the density kernel, where the source density kernel differs
  // (else empty): numerics.source_density_surface_fallback reads it.
  std::vector<double> density_kernel_density;
  std::vector<double> divergence;      // MPS divergence of u^k, density kernel (1/s)

  // At the particles' current positions; the list must be fresh.
  void compute(const ParticleSet<Dim>& particles, const Discretisation<Dim>& disc);
};

extern template struct StartState<2>;
extern template struct StartState<3>;

}  // namespace smps
