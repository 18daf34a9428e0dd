#include "smps/step/correction.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
Correction<Dim>::Correction(const NumericsConfig& num, const KernelSet& kernels)
    : gradient_(make_pressure_gradient<Dim>(num, kernels)),
      minimum_over_solved_(num.wall_pressure == WallPressure::SolvedWet) {}

template <int Dim>
std::size_t Correction<Dim>::evaluate_gradient(const ParticleSet<Dim>& ps, const std::vector<ParticleKind>& kinds,
                                               const Discretisation<Dim>& disc, const Vec<Dim>* extrapolation) {
  const std::size_t n = ps.size();
  is_fluid_.resize(n);
  for (std::size_t i = 0; i < n; ++i) is_fluid_[i] = ps.kind[i] == ParticleKind::Fluid;
  GradientInput<Dim> in{disc.pairs(), kinds, ps.pressure, is_fluid_};
  in.dummy_gradient = extrapolation;
  in.minimum_over_solved = minimum_over_solved_;
  in.free_surface = &ps.free_surface;
  return gradient_->evaluate(in, grad_);
}

template <int Dim>
std::size_t Correction<Dim>::apply(ParticleSet<Dim>& ps, const std::vector<ParticleKind>& kinds,
                                   const Discretisation<Dim>& disc, double rho, const Vec<Dim>* extrapolation,
                                   double dt) {
  const std::size_t fallbacks = evaluate_gradient(ps, kinds, disc, extrapolation);
  parallel_for(ps.size(), [&](std::size_t i) {
    if (!is_fluid_[i]) return;
    const Vec<Dim> du = (-dt / rho) * grad_[i];
    ps.velocity[i] += du;
    ps.position[i] += dt * du;
  });
  return fallbacks;
}

template <int Dim>
std::size_t Correction<Dim>::displace(ParticleSet<Dim>& ps, const std::vector<ParticleKind>& kinds,
                                      const Discretisation<Dim>& disc, double rho, const Vec<Dim>* extrapolation,
                                      double dt, double max_move) {
  const std::size_t fallbacks = evaluate_gradient(ps, kinds, disc, extrapolation);
  parallel_for(ps.size(), [&](std::size_t i) {
    if (!is_fluid_[i]) return;
    Vec<Dim> dx = (-dt * dt / rho) * grad_[i];
    const double len = dx.norm();
    if (len > max_move) dx *= max_move / len;
    ps.position[i] += dx;
  });
  return fallbacks;
}

template class Correction<2>;
template class Correction<3>;

}  // namespace smps
