#pragma once
// Simulation<Dim>: owns the particles and the time, and advances them by the
// semi-implicit step (predict, detect surface, solve the PPE, correct). It
// derives everything it can (neighbour lists, reference densities, surface
// flags, correction matrices) from the particles, so a restart from any
// ParticleSet is safe.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "smps/config.hpp"
#include "smps/particles.hpp"

namespace smps {

// What one step did: the numbers a progress line, a diagnostics row or a
// co-simulation reply needs.
struct StepReport {
  long step = 0;            // steps completed after this one
  double time = 0.0;        // simulated time after the step (s)
  double dt = 0.0;          // the step taken (s)
  int ppe_iterations = 0;   // 1 for a direct solve
  double ppe_residual = 0;  // |A p - b| / |b|
  std::size_t ppe_unknowns = 0;
  std::size_t surface_particles = 0;
  std::size_t gradient_fallbacks = 0;  // particles where L_i was near singular
  double max_speed = 0.0;   // after the step (m/s)
  bool neighbor_rebuild = false;
  double seconds_ppe = 0.0;    // wall time in PPE assembly + solve
  double seconds_total = 0.0;  // wall time of the whole step
};

// Time-step limits in force (s).
struct TimeStepLimits {
  double courant = std::numeric_limits<double>::infinity();
  double viscous = std::numeric_limits<double>::infinity();
  double max_dt = std::numeric_limits<double>::infinity();
  double chosen() const;
};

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
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  // Advances by min(stable dt, dt_cap). Throws std::runtime_error if the
  // pressure solve fails.
  StepReport step(double dt_cap = std::numeric_limits<double>::infinity());

  TimeStepLimits time_step_limits() const;
  // NaN, particles out of the domain.
  HealthCheck check_health() const;

  const ParticleSet<Dim>& particles() const;
  const SceneSetup& setup() const;
  double time() const;
  long step_count() const;
  double spacing() const;
  // Reference number density n0 of the density kernel on the initial lattice.
  double reference_density() const;

  // Parameters that may change between steps. Each validates its value and
  // throws std::invalid_argument naming the field.
  void set_gravity(const Vec3& g);
  void set_viscosity(double kinematic_viscosity);
  void set_courant(double courant);
  void set_max_dt(double max_dt);
  void set_numerics(const NumericsConfig& numerics);  // kernels/radii must not change
  void set_wall_velocity(const std::string& group, const Vec3& velocity);

  // Force of the fluid on each wall group (N per unit depth in 2D), from the
  // last pressure field; indexed like particles().group_names.
  std::vector<Vec<Dim>> wall_forces() const;
  // Smallest distance between two particles, in units of l0 (fluid-fluid and
  // fluid-wall pairs).
  double min_pair_distance() const;
  double kinetic_energy() const;  // per unit depth in 2D (J/m)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace smps
