#pragma once
// Stage 4b of the step (an option, numerics.position_correction =
// DENSITY_PROJECTION): after the correction, a second PPE whose source is
// the number-density error at the corrected positions,
//   <lap q>_i = (rho / dt^2) c (n_i - n0) / n0,   c = position_correction_relaxation,
// and its gradient moves the particles, x_i -= (dt^2 / rho) <grad q>_i (each
// move capped at position_correction_max l0, so that a fluid far from n0,
// a block released compressed, is not thrown through a wall in one step),
// leaving their velocities as the first projection made them. This is the
// density-invariance step of the two-step projection of Hu and Adams (2007):
// the velocity projection can then drive div u to zero on its own (the
// corrected divergence, numerics.ppe_source = MIXED_CORRECTED with a small
// gamma) while this step keeps the spacing, which a divergence-free source
// alone lets drift until the bottom rows sink through a wall.
//
// q is clipped at zero (only compression is corrected: a free surface's
// kernel deficit is not a density error to close), surface particles carry
// q = 0, and walls are solved with dummies left out whatever the scene's
// wall_pressure says (q is not a hydrostatic pressure to extrapolate).
#include <memory>
#include <vector>

#include "smps/step/correction.hpp"
#include "smps/step/density_and_surface.hpp"
#include "smps/step/pressure_stage.hpp"

namespace smps {

template <int Dim>
class DensityProjection {
 public:
  DensityProjection() = default;
  DensityProjection(const NumericsConfig& numerics, const KernelSet& kernels, double l0);

  bool enabled() const { return parts_ != nullptr; }
  // Moves the fluid particles. Leaves number_density and free_surface at
  // the corrected positions (before this step's displacement); pressure and
  // velocity are untouched. Throws std::runtime_error when the solver fails.
  void apply(ParticleSet<Dim>& particles, Discretisation<Dim>& disc, int reorder_interval, double density,
             double dt, StepReport& report);

 private:
  static NumericsConfig projection_numerics(NumericsConfig numerics);

  // Built only when the scene asks for the projection, so that a scene
  // without it pays nothing at start-up or on a parameter change.
  struct Parts {
    double max_move;  // m
    // The density read with the gradient's kernel: a smooth, wide kernel
    // sums to the volume of a strained lattice, where the rational kernel's
    // singularity reads the short spacing of a stretched drop as compression.
    KernelSet volume_kernels;
    DensityAndSurface<Dim> surface;
    PressureStage<Dim> pressure;
    Correction<Dim> gradient;
    std::vector<double> volume_density;
    std::vector<double> q;  // work array, swapped with the pressure
  };
  std::unique_ptr<Parts> parts_;
};

extern template class DensityProjection<2>;
extern template class DensityProjection<3>;

}  // namespace smps
