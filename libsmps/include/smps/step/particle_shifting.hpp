#pragma once
// Stage 5 of the step (an option, numerics.shifting): Fickian particle
// shifting (Lind, Xu, Stansby and Rogers 2012), which moves each fluid
// particle down the gradient of the particle concentration so that the
// distribution stays near-isotropic:
//   dr_i = -D grad C_i,   D = A l0 |u_i| dt   (Skillen et al. 2013),
//   grad C_i = sum_j V_j [1 + R (W_ij / W(l0))^4] grad_i W_ij,  R = 0.2,
// with W the SPH quintic of support 3 l0 and V_j = l0^d, summed over fluid,
// wall and dummy neighbours (so that no particle is pushed into a wall). At
// the free surface, and next to it, the normal component is removed
// (Khayyer, Gotoh and Shimizu 2017): shifting there would push particles out
// of the fluid. Each shift is capped at shifting_max l0. Under
// SHIFTING_FICKIAN_MEAN_FRAME the speed in D is |u_i - U|, U the fluid's mean
// velocity: |u_i| shifts the corners of a block in free fall, whose exact
// solution is a rigid fall, and a frame moving with it would not.
// With shifting_velocity_correction the particle's velocity follows it,
// u_i += (grad u)_i dr_i (Xu, Stansby and Laurence 2009; Lind et al. 2012),
// the gradient fitted by weighted least squares to the fluid neighbours
// before any has moved, so that a linear flow is left exactly as it was.
#include <vector>

#include "smps/step/discretisation.hpp"

namespace smps {

template <int Dim>
class ParticleShifting {
 public:
  ParticleShifting() = default;
  ParticleShifting(const NumericsConfig& numerics, double l0);

  bool enabled() const { return enabled_; }
  // Moves the fluid particles; returns the largest shift (m).
  double apply(ParticleSet<Dim>& particles, const Discretisation<Dim>& disc, double dt);

 private:
  // (grad u)_i dr_i, or zero where the fluid neighbours do not span the
  // space (a chain of spray).
  Vec<Dim> velocity_change(const ParticleSet<Dim>& particles, const NeighborList<Dim>& list, std::size_t i,
                           const Vec<Dim>& dr) const;

  bool enabled_ = false, mean_frame_ = false, velocity_correction_ = false;
  double l0_ = 0.0, coefficient_ = 0.0, max_shift_ = 0.0;
  Kernel kernel_;
  double w_l0_ = 1.0, volume_ = 1.0;
  std::vector<Vec<Dim>> shift_, dvel_;   // work arrays, reused
  std::vector<std::uint8_t> near_surface_;
};

extern template class ParticleShifting<2>;
extern template class ParticleShifting<3>;

}  // namespace smps
