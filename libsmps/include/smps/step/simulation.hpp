#pragma once
// Simulation<Dim>: owns the particles and the time, and advances them by the
// semi-implicit step, a fixed sequence of stages (src/step/simulation.cpp):
// time step, prediction, density and surface, pressure, correction,
// collision. It derives everything it can (neighbour lists, reference
// densities, surface flags, correction matrices) from the particles, so a
// restart from any ParticleSet is safe; an exact continuation (a checkpoint)
// goes through SimulationState.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "smps/particles/particle_set.hpp"
#include "smps/setup/scene_setup.hpp"
#include "smps/step/simulation_state.hpp"
#include "smps/step/step_report.hpp"
#include "smps/step/time_step.hpp"

namespace smps {

// Why a state is not fit to continue; empty when it is.
struct HealthCheck {
  bool ok = true;
  std::string reason;
};

template <int Dim>
class Simulation {
 public:
  // Builds the particles from the scene's fluid regions and walls.
  explicit Simulation(const SceneSetup& setup);
  // Starts from given particles (tests, restarts). Group names must match the
  // setup's walls where walls move.
  Simulation(const SceneSetup& setup, ParticleSet<Dim> particles);
  // Continues from an exported state (smps/step/simulation_state.hpp):
  // with the setup in force when it was exported and the same number of
  // OpenMP threads, the steps are bit for bit those the exporting
  // simulation would have taken. Throws std::invalid_argument when the
  // state does not fit the setup (array sizes, wall groups).
  Simulation(const SceneSetup& setup, SimulationState<Dim> state);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Advances by min(stable dt, dt_cap). Throws std::runtime_error if the
  // pressure solve fails.
  StepReport step(double dt_cap = std::numeric_limits<double>::infinity());

  TimeStepLimits time_step_limits() const;
  // Not fit to continue: a non-finite position, velocity or pressure, or
  // more fluid removed than setup().max_removed_fraction allows.
  HealthCheck check_health() const;

  const ParticleSet<Dim>& particles() const;
  // Everything the next steps depend on, between steps (a copy).
  SimulationState<Dim> state() const;
  const SceneSetup& setup() const;
  double time() const;
  long step_count() const;
  double spacing() const;
  // Reference number density n0 of the density kernel on the initial lattice.
  double reference_density() const;

  // Replaces the setup between steps, all or nothing: `next` must pass
  // validate() and change none of the fields fixed once the particles are
  // built (fixed_field_changes()). Throws std::invalid_argument listing
  // every problem, each naming its field, and then changes nothing.
  // This is the one way parameters change during a run (gravity,
  // viscosity, every numerics option but the kernels and the skin).
  void apply_setup(const SceneSetup& next);
  // A wall group's prescribed velocity (a co-simulation's coupling).
  void set_wall_velocity(const std::string& group, const Vec3& velocity);

  // Force of the fluid on each wall group (N per unit depth in 2D), from the
  // last pressure field; indexed like particles().group_names.
  std::vector<Vec<Dim>> wall_forces() const;
  // Smallest distance between two particles, in units of l0 (fluid-fluid and
  // fluid-wall pairs).
  double min_pair_distance() const;
  double kinetic_energy() const;  // per unit depth in 2D (J/m)
  // Fluid particles taken out so far because they left the domain, and the
  // fluid the run started with.
  std::size_t removed_count() const;
  std::size_t initial_fluid_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace smps
