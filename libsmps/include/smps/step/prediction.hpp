#pragma once
// Stage 1 of the step, the explicit part: u* = u + dt (nu lap u + g) for the
// fluid (viscosity skipped when nu = 0; the walls' velocity in it as
// numerics.wall_velocity says, the Laplacian as numerics.viscous_laplacian
// says), walls take their group's velocity, and every
// particle moves by dt u*.
#include <vector>

#include "smps/step/discretisation.hpp"
#include "smps/step/step_report.hpp"
#include "smps/step/wall_groups.hpp"

namespace smps {

template <int Dim>
class Prediction {
 public:
  // The list is refreshed first when viscosity needs it.
  void apply(ParticleSet<Dim>& particles, Discretisation<Dim>& disc, const WallGroups<Dim>& walls,
             const Vec<Dim>& gravity, double viscosity, WallVelocity wall_velocity, ViscousLaplacian laplacian,
             int reorder_interval, double dt, StepReport& report);

 private:
  std::vector<Vec<Dim>> lap_u_;      // work array, reused
  std::vector<Vec<Dim>> viscous_u_;  // the velocities the viscous term sees, when walls are mirrored
};

extern template class Prediction<2>;
extern template class Prediction<3>;

}  // namespace smps
