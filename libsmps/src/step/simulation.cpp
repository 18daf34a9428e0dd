#include "smps/step/simulation.hpp"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <stdexcept>

#include "smps/common/parallel.hpp"
#include "smps/particles/lattice.hpp"
#include "smps/setup/validate.hpp"
#include "smps/step/collision.hpp"
#include "smps/step/correction.hpp"
#include "smps/step/density_and_surface.hpp"
#include "smps/step/density_projection.hpp"
#include "smps/step/discretisation.hpp"
#include "smps/step/particle_shifting.hpp"
#include "smps/step/prediction.hpp"
#include "smps/step/pressure_stage.hpp"
#include "smps/step/start_state.hpp"
#include "smps/step/wall_groups.hpp"
#include "smps/step/wall_pressure.hpp"

namespace smps {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string joined(const std::vector<std::string>& problems) {
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
  return all;
}
}  // namespace

// The stages the numerics options select, rebuilt together whenever the
// setup changes.
template <int Dim>
struct StageStrategies {
  DensityAndSurface<Dim> surface;
  PressureStage<Dim> pressure;
  Correction<Dim> correction;
  DensityProjection<Dim> projection;
  ParticleShifting<Dim> shifting;

  StageStrategies() = default;
  StageStrategies(const NumericsConfig& num, const KernelSet& kernels, double l0)
      : surface(num, kernels, l0),
        pressure(num, kernels, l0),
        correction(num, kernels),
        projection(num, kernels, l0),
        shifting(num, l0) {}
};

template <int Dim>
struct Simulation<Dim>::Impl {
  // State: the setup in force, the particles, the clock.
  SceneSetup setup;
  ParticleSet<Dim> ps;
  double time = 0.0;
  long steps = 0;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  Vec<Dim> domain_lo, domain_hi;
  std::size_t initial_fluid = 0, removed = 0;
  std::vector<std::uint32_t> escaped;  // work array, reused

  // What the stages share, and the stages themselves.
  Discretisation<Dim> disc;
  WallGroups<Dim> walls;
  StartState<Dim> start;
  Prediction<Dim> prediction;
  StageStrategies<Dim> stages;
  Collision<Dim> collision;
  WallPressureModel<Dim> wall_pressure;

  void init();
  void restore(SimulationState<Dim> state);
  void remove_escaped(StepReport& rep);
  void configure(const SceneSetup& next);
  double time_step(double dt_cap) const;
  StepReport step(double dt_cap);
};

template <int Dim>
void Simulation<Dim>::Impl::configure(const SceneSetup& next) {
  // Build first, then commit: nothing below throws once the stages exist.
  StageStrategies<Dim> built(next.numerics, disc.kernels(), next.spacing);
  setup = next;
  stages = std::move(built);
  gravity = to_vec<Dim>(setup.gravity);
  stages.pressure.set_body_force(setup.material.density * gravity);
  stages.pressure.set_dynamic_viscosity(setup.material.density * setup.material.kinematic_viscosity);
  wall_pressure = WallPressureModel<Dim>(setup.numerics, setup.material.density, gravity);
  collision.configure(setup.numerics.collision_velocity);
  if (setup.numerics.threads > 0) omp_set_num_threads(setup.numerics.threads);
}

template <int Dim>
void Simulation<Dim>::Impl::init() {
  if (!(setup.spacing > 0.0)) throw std::invalid_argument("spacing: must be positive");
  disc = Discretisation<Dim>(setup.numerics, setup.spacing);
  configure(setup);
  walls = WallGroups<Dim>(setup, ps);
  if (setup.domain) {
    domain_lo = to_vec<Dim>(setup.domain->min);
    domain_hi = to_vec<Dim>(setup.domain->max);
  } else {
    domain_lo = domain_hi = ps.size() ? ps.position[0] : Vec<Dim>::Zero();
    for (const auto& x : ps.position) {
      domain_lo = domain_lo.cwiseMin(x);
      domain_hi = domain_hi.cwiseMax(x);
    }
    const Vec<Dim> size = (domain_hi - domain_lo).cwiseMax(Vec<Dim>::Constant(10.0 * setup.spacing));
    domain_lo -= size;
    domain_hi += size;
  }
  initial_fluid = ps.count(ParticleKind::Fluid);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    const Vec<Dim>& x = ps.position[i];
    if ((x.array() < domain_lo.array()).any() || (x.array() > domain_hi.array()).any())
      throw std::invalid_argument("domain: does not contain the fluid (particle " + std::to_string(ps.id[i]) +
                                  " starts outside it)");
  }
  disc.refresh(ps, setup.numerics.reorder_interval);
  stages.surface.apply(ps, wall_pressure.pressure_kinds(ps), disc);
}

// A checkpoint's state: what init() would derive from the particles (the
// domain, the fluid count, the list, the last step's densities and surface
// flags) is taken from the state instead.
template <int Dim>
void Simulation<Dim>::Impl::restore(SimulationState<Dim> state) {
  if (!(setup.spacing > 0.0)) throw std::invalid_argument("spacing: must be positive");
  const auto& p = state.particles;
  const std::size_t n = p.size();
  if (p.velocity.size() != n || p.pressure.size() != n || p.number_density.size() != n || p.kind.size() != n ||
      p.free_surface.size() != n || p.wall_group.size() != n || p.id.size() != n ||
      (!p.face.empty() && p.face.size() != n))
    throw std::invalid_argument("state: particle arrays of different lengths");
  if (state.wall_velocity.size() != p.group_names.size())
    throw std::invalid_argument("state: " + std::to_string(state.wall_velocity.size()) + " wall velocities for " +
                                std::to_string(p.group_names.size()) + " wall groups");
  for (const auto& w : setup.walls)
    if (!w.group.empty() && p.group_index(w.group) < 0)
      throw std::invalid_argument("walls: group '" + w.group + "' is not in the state");
  ps = std::move(state.particles);
  time = state.time;
  steps = state.steps;
  initial_fluid = state.initial_fluid;
  removed = state.removed;
  domain_lo = state.domain_min;
  domain_hi = state.domain_max;
  disc = Discretisation<Dim>(setup.numerics, setup.spacing);
  configure(setup);
  walls = WallGroups<Dim>(setup, ps);
  for (std::size_t g = 0; g < state.wall_velocity.size(); ++g) walls.set_velocity(static_cast<int>(g), state.wall_velocity[g]);
  walls.update_forces(ps);
  disc.restore(state.list, ps.kind);
}

template <int Dim>
void Simulation<Dim>::Impl::remove_escaped(StepReport& rep) {
  // Fluid that left the domain (spray thrown out of an open tank) is taken
  // out and counted, as mature particle codes do; a non-finite position is
  // a blow-up instead, which check_health reports.
  escaped.clear();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid || !ps.position[i].allFinite()) continue;
    const Vec<Dim>& x = ps.position[i];
    if ((x.array() < domain_lo.array()).any() || (x.array() > domain_hi.array()).any())
      escaped.push_back(static_cast<std::uint32_t>(i));
  }
  if (escaped.empty()) return;
  for (const std::uint32_t i : escaped) {
    RemovedParticle r;
    r.id = ps.id[i];
    for (int d = 0; d < Dim; ++d) r.position[static_cast<std::size_t>(d)] = ps.position[i][d];
    rep.removed.push_back(r);
  }
  ps.erase(escaped);
  removed += escaped.size();
  // Rebuilt now: diagnostics between steps read the list.
  disc.invalidate();
  disc.refresh(ps, setup.numerics.reorder_interval);
}

template <int Dim>
double Simulation<Dim>::Impl::time_step(double dt_cap) const {
  const double dt = std::min(smps::time_step_limits(ps, setup).chosen(), dt_cap);
  if (!(dt >= setup.numerics.min_dt))
    throw std::runtime_error("time step " + std::to_string(dt) + " s fell below numerics.min_dt (max speed " +
                             std::to_string(max_fluid_speed(ps)) + " m/s)");
  return dt;
}

template <int Dim>
StepReport Simulation<Dim>::Impl::step(double dt_cap) {
  const auto t0 = Clock::now();
  const double t_list = disc.list().seconds();
  const NumericsConfig& num = setup.numerics;
  const double rho = setup.material.density;
  StepReport rep;

  const Vec<Dim>* ppe_extrapolation = wall_pressure.extrapolation_gradient();

  const double dt = time_step(dt_cap);
  const bool start_state = stages.pressure.needs_start_state();
  // The start state is indexed like the particles: from its computation to
  // the pressure stage that reads it, a list rebuild must not reorder them
  // (the reorder waits for a rebuild at the start of a later step).
  const int reorder_before_ppe = start_state ? 0 : num.reorder_interval;
  if (start_state) {
    if (disc.refresh(ps, num.reorder_interval)) rep.neighbor_rebuild = true;
    start.compute(ps, disc);
  }
  prediction.apply(ps, disc, walls, gravity, setup.material.kinematic_viscosity, num.wall_velocity,
                   num.viscous_laplacian, reorder_before_ppe, dt, rep);
  if (disc.refresh(ps, reorder_before_ppe)) rep.neighbor_rebuild = true;
  const std::vector<ParticleKind>& pressure_kinds = wall_pressure.pressure_kinds(ps);
  rep.surface_particles = stages.surface.apply(ps, pressure_kinds, disc);
  const auto t_ppe = Clock::now();
  stages.pressure.apply(ps, pressure_kinds, disc, rho, ppe_extrapolation, start_state ? &start : nullptr, dt, rep);
  rep.seconds_ppe = seconds_since(t_ppe);
  wall_pressure.fill_wall_pressure(ps, disc);
  rep.gradient_fallbacks =
      stages.correction.apply(ps, pressure_kinds, disc, rho, wall_pressure.gradient_extrapolation(), dt);
  walls.update_forces(ps);
  if (stages.projection.enabled()) stages.projection.apply(ps, disc, num.reorder_interval, rho, dt, rep);
  if (num.collision)
    collision.apply(ps, PairGeometry<Dim>{disc.list(), ps.position}, disc.kernels().density,
                    num.collision_distance * setup.spacing, num.collision_restitution, dt);
  if (stages.shifting.enabled()) stages.shifting.apply(ps, disc, dt);
  remove_escaped(rep);

  time += dt;
  ++steps;
  rep.step = steps;
  rep.time = time;
  rep.dt = dt;
  rep.max_speed = max_fluid_speed(ps);
  rep.seconds_total = seconds_since(t0);
  rep.seconds_neighbors = disc.list().seconds() - t_list;
  rep.seconds_operators = rep.seconds_total - rep.seconds_neighbors - rep.seconds_ppe_assembly - rep.seconds_ppe_solve;
  return rep;
}

template <int Dim>
Simulation<Dim>::Simulation(const SceneSetup& setup) : Simulation(setup, build_particles<Dim>(setup)) {}

template <int Dim>
Simulation<Dim>::Simulation(const SceneSetup& setup, ParticleSet<Dim> particles) : impl_(std::make_unique<Impl>()) {
  impl_->setup = setup;
  impl_->ps = std::move(particles);
  impl_->init();
}

template <int Dim>
Simulation<Dim>::Simulation(const SceneSetup& setup, SimulationState<Dim> state) : impl_(std::make_unique<Impl>()) {
  impl_->setup = setup;
  impl_->restore(std::move(state));
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;
template <int Dim>
Simulation<Dim>::Simulation(Simulation&&) noexcept = default;
template <int Dim>
Simulation<Dim>& Simulation<Dim>::operator=(Simulation&&) noexcept = default;

template <int Dim>
StepReport Simulation<Dim>::step(double dt_cap) {
  return impl_->step(dt_cap);
}

template <int Dim>
TimeStepLimits Simulation<Dim>::time_step_limits() const {
  return smps::time_step_limits(impl_->ps, impl_->setup);
}

template <int Dim>
HealthCheck Simulation<Dim>::check_health() const {
  const auto& ps = impl_->ps;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    if (!ps.position[i].allFinite() || !ps.velocity[i].allFinite() || !std::isfinite(ps.pressure[i]))
      return {false, "non-finite state (NaN or Inf) at particle " + std::to_string(ps.id[i])};
  }
  const double limit = impl_->setup.max_removed_fraction;
  const double fraction =
      impl_->initial_fluid ? static_cast<double>(impl_->removed) / static_cast<double>(impl_->initial_fluid) : 0.0;
  if (fraction > limit) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "%zu of %zu fluid particles (%.3g %%) left the domain, more than max_removed_fraction (%.3g %%)",
                  impl_->removed, impl_->initial_fluid, 100.0 * fraction, 100.0 * limit);
    return {false, text};
  }
  return {};
}

template <int Dim>
const ParticleSet<Dim>& Simulation<Dim>::particles() const {
  return impl_->ps;
}
template <int Dim>
SimulationState<Dim> Simulation<Dim>::state() const {
  const Impl& m = *impl_;
  SimulationState<Dim> s;
  s.particles = m.ps;
  s.time = m.time;
  s.steps = m.steps;
  s.initial_fluid = m.initial_fluid;
  s.removed = m.removed;
  s.domain_min = m.domain_lo;
  s.domain_max = m.domain_hi;
  for (std::size_t g = 0; g < m.ps.group_names.size(); ++g) s.wall_velocity.push_back(m.walls.velocity(static_cast<int>(g)));
  s.list = m.disc.state();
  return s;
}
template <int Dim>
const SceneSetup& Simulation<Dim>::setup() const {
  return impl_->setup;
}
template <int Dim>
double Simulation<Dim>::time() const {
  return impl_->time;
}
template <int Dim>
long Simulation<Dim>::step_count() const {
  return impl_->steps;
}
template <int Dim>
double Simulation<Dim>::spacing() const {
  return impl_->setup.spacing;
}
template <int Dim>
double Simulation<Dim>::reference_density() const {
  return impl_->disc.kernels().ref_density.n0;
}

template <int Dim>
void Simulation<Dim>::apply_setup(const SceneSetup& next) {
  std::vector<std::string> problems = validate(next);
  for (auto& p : fixed_field_changes(impl_->setup, next)) problems.push_back(std::move(p));
  if (!problems.empty()) throw std::invalid_argument(joined(problems));
  impl_->configure(next);
}

template <int Dim>
void Simulation<Dim>::set_wall_velocity(const std::string& group, const Vec3& v) {
  const int g = impl_->ps.group_index(group);
  if (g < 0) throw std::invalid_argument("wall group '" + group + "' does not exist");
  for (double c : v)
    if (!std::isfinite(c)) throw std::invalid_argument("wall velocity: components must be finite");
  impl_->walls.set_velocity(g, to_vec<Dim>(v));
}

template <int Dim>
std::vector<Vec<Dim>> Simulation<Dim>::wall_forces() const {
  return impl_->walls.forces();
}

template <int Dim>
double Simulation<Dim>::min_pair_distance() const {
  const auto& ps = impl_->ps;
  const auto& list = impl_->disc.list();
  const auto& idx = list.indices();
  double m2 = std::numeric_limits<double>::infinity();
  parallel_region(threads_for(ps.size()), [&] {
#pragma omp for reduction(min : m2) schedule(static)
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        if (ps.kind[j] == ParticleKind::Dummy) continue;
        m2 = std::min(m2, (ps.position[j] - ps.position[i]).squaredNorm());
      }
    }
  });
  return std::sqrt(m2) / impl_->setup.spacing;
}

template <int Dim>
double Simulation<Dim>::kinetic_energy() const {
  const auto& ps = impl_->ps;
  const double m = impl_->setup.material.density * std::pow(impl_->setup.spacing, Dim);
  double e = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) e += 0.5 * m * ps.velocity[i].squaredNorm();
  return e;
}

template <int Dim>
std::size_t Simulation<Dim>::removed_count() const {
  return impl_->removed;
}

template <int Dim>
std::size_t Simulation<Dim>::initial_fluid_count() const {
  return impl_->initial_fluid;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace smps
