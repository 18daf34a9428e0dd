#pragma once
// Stage 4 of the step: the scene's pressure gradient moves the fluid,
// u' = -(dt / rho) <grad p>, u = u* + u', x = x* + dt u'.
#include <memory>
#include <vector>

#include "smps/operators/pressure_gradient.hpp"
#include "smps/step/discretisation.hpp"

namespace smps {

template <int Dim>
class Correction {
 public:
  Correction() = default;
  Correction(const NumericsConfig& numerics, const KernelSet& kernels);

  // Returns the number of particles whose gradient fell back to a simpler
  // form.
  // pressure_kinds and extrapolation: how walls and dummies take part
  // (step/wall_pressure.hpp).
  std::size_t apply(ParticleSet<Dim>& particles, const std::vector<ParticleKind>& pressure_kinds,
                    const Discretisation<Dim>& disc, double density, const Vec<Dim>* extrapolation, double dt);
  // The same gradient moving the positions only, x = x - (dt^2 / rho)
  // <grad p>, each move capped at max_move (m): a position correction
  // (step/density_projection.hpp).
  std::size_t displace(ParticleSet<Dim>& particles, const std::vector<ParticleKind>& pressure_kinds,
                       const Discretisation<Dim>& disc, double density, const Vec<Dim>* extrapolation, double dt,
                       double max_move);

 private:
  std::size_t evaluate_gradient(const ParticleSet<Dim>& particles, const std::vector<ParticleKind>& pressure_kinds,
                                const Discretisation<Dim>& disc, const Vec<Dim>* extrapolation);

  std::unique_ptr<PressureGradient<Dim>> gradient_;
  bool minimum_over_solved_ = false;
  std::vector<Vec<Dim>> grad_;         // work arrays, reused
  std::vector<std::uint8_t> is_fluid_;
};

extern template class Correction<2>;
extern template class Correction<3>;

}  // namespace smps
