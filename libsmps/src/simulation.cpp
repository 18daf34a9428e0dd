#include "smps/simulation.hpp"

#include "smps/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "smps/free_surface.hpp"
#include "smps/kernel.hpp"
#include "smps/lattice.hpp"
#include "smps/neighbors.hpp"
#include "smps/operators.hpp"
#include "smps/pressure.hpp"

namespace smps {

double TimeStepLimits::chosen() const { return std::min({courant, viscous, max_dt}); }

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

template <int Dim>
struct Simulation<Dim>::Impl {
  SceneSetup setup;
  ParticleSet<Dim> ps;
  double l0 = 0.0;
  double time = 0.0;
  long steps = 0;

  Kernel k_density, k_laplacian, k_gradient;
  LatticeReference ref_density, ref_laplacian, ref_gradient;
  double laplacian_coef = 0.0;  // 2d / (lambda n0) of the Laplacian kernel
  double list_radius = 0.0, skin = 0.0;
  long rebuilds_since_reorder = 0;

  NeighborList<Dim> list;
  PairCache<Dim> cache;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  std::vector<Vec<Dim>> group_velocity, group_force;
  Vec<Dim> domain_lo, domain_hi;

  // per-step work arrays, reused
  std::vector<Vec<Dim>> lap_u, grad;
  std::vector<double> source, divergence, volume_n;
  std::vector<std::uint8_t> is_fluid;
  std::vector<int> group_scratch;
  PpeSystem ppe;
  std::unique_ptr<PressureSolver> solver;

  void configure_numerics();
  void init();
  void refresh_list(bool allow_reorder);
  void compute_surface_and_density();
  double max_fluid_speed() const;
  void compute_wall_forces();
  void collide(double dt);
  StepReport step(double dt_cap);
};

template <int Dim>
void Simulation<Dim>::Impl::configure_numerics() {
  const NumericsConfig& num = setup.numerics;
  k_density = Kernel(num.density_kernel.type, num.density_kernel.radius * l0, Dim);
  k_laplacian = Kernel(num.laplacian_kernel.type, num.laplacian_kernel.radius * l0, Dim);
  k_gradient = Kernel(num.gradient_kernel.type, num.gradient_kernel.radius * l0, Dim);
  ref_density = lattice_reference(k_density, l0, Dim);
  ref_laplacian = lattice_reference(k_laplacian, l0, Dim);
  ref_gradient = lattice_reference(k_gradient, l0, Dim);
  laplacian_coef = 2.0 * Dim / (ref_laplacian.lambda * ref_laplacian.n0);
  skin = num.neighbor_skin * l0;
  list_radius = std::max({k_density.radius(), k_laplacian.radius(), k_gradient.radius()}) + skin;
  solver = make_pressure_solver(num.solver, num.solver_tolerance, num.solver_max_iterations);
  if (num.threads > 0) omp_set_num_threads(num.threads);
}

template <int Dim>
void Simulation<Dim>::Impl::init() {
  l0 = setup.spacing;
  if (!(l0 > 0.0)) throw std::invalid_argument("spacing: must be positive");
  configure_numerics();
  gravity = to_vec<Dim>(setup.gravity);
  group_velocity.assign(ps.group_names.size(), Vec<Dim>::Zero());
  group_force.assign(ps.group_names.size(), Vec<Dim>::Zero());
  for (const auto& w : setup.walls) {
    const int g = ps.group_index(w.group);
    if (g >= 0) group_velocity[static_cast<std::size_t>(g)] = to_vec<Dim>(w.velocity);
  }
  if (setup.domain) {
    domain_lo = to_vec<Dim>(setup.domain->min);
    domain_hi = to_vec<Dim>(setup.domain->max);
  } else {
    domain_lo = domain_hi = ps.size() ? ps.position[0] : Vec<Dim>::Zero();
    for (const auto& x : ps.position) {
      domain_lo = domain_lo.cwiseMin(x);
      domain_hi = domain_hi.cwiseMax(x);
    }
    const Vec<Dim> size = (domain_hi - domain_lo).cwiseMax(Vec<Dim>::Constant(10.0 * l0));
    domain_lo -= size;
    domain_hi += size;
  }
  refresh_list(true);
  compute_surface_and_density();
}

template <int Dim>
void Simulation<Dim>::Impl::refresh_list(bool allow_reorder) {
  const int every = setup.numerics.reorder_interval;
  if (allow_reorder && every > 0 && (list.builds() == 0 || rebuilds_since_reorder >= every)) {
    ps.permute(list.cell_order(ps.position, list_radius));
    rebuilds_since_reorder = 0;
  }
  list.build(ps.position, ps.kind, list_radius);
  ++rebuilds_since_reorder;
  is_fluid.resize(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) is_fluid[i] = ps.kind[i] == ParticleKind::Fluid;
}

template <int Dim>
void Simulation<Dim>::Impl::compute_surface_and_density() {
  cache.update(list, ps.position, &k_density, &k_laplacian, &k_gradient);
  number_density(list, cache.w_density, ps.number_density);
  const NumericsConfig& num = setup.numerics;
  SurfaceCriteria c;
  c.rule = num.surface_rule;
  c.beta = num.surface_beta;
  c.n0 = ref_density.n0;
  c.neighbor_ratio = num.surface_neighbor_ratio;
  c.n0_neighbors = ref_density.neighbors;
  c.density_radius = k_density.radius();
  c.centroid_offset = num.surface_centroid_offset * l0;
  detect_free_surface(list, cache, ps.kind, ps.number_density, c, ps.free_surface);
  release_isolated_groups(list, cache.w_laplacian, ps.kind, 2 * static_cast<std::size_t>(ref_laplacian.neighbors),
                          ps.free_surface, group_scratch);
}

template <int Dim>
double Simulation<Dim>::Impl::max_fluid_speed() const {
  double m2 = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) m2 = std::max(m2, ps.velocity[i].squaredNorm());
  return std::sqrt(m2);
}

template <int Dim>
void Simulation<Dim>::Impl::compute_wall_forces() {
  // The pressure on each wetted face, integrated: F_g = -sum_k p_k face_k
  // over the first-layer particles of group g (face_k points into the fluid).
  // A wall particle's pressure comes from the same PPE as the fluid's, so this
  // is the force the fluid exerts, whatever gradient form moves the fluid.
  for (auto& f : group_force) f.setZero();
  if (ps.face.size() != ps.size()) return;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    if (ps.kind[k] != ParticleKind::Wall || ps.wall_group[k] < 0) continue;
    group_force[static_cast<std::size_t>(ps.wall_group[k])] -= ps.pressure[k] * ps.face[k];
  }
}

template <int Dim>
void Simulation<Dim>::Impl::collide(double dt) {
  // Standard MPS collision model: pairs closer than alpha l0 and approaching
  // exchange the normal momentum with restitution e. Gathered per particle
  // from the pre-collision velocities, so the loop is race-free.
  const NumericsConfig& num = setup.numerics;
  const double rc = num.collision_distance * l0;
  const double e = num.collision_restitution;
  const auto& idx = list.indices();
  grad.resize(ps.size());  // reused as the velocity change
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(ps.size()) >= kParallelMinItems)
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    Vec<Dim> du = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      const Vec<Dim> r = ps.position[j] - ps.position[i];
      const double d = r.norm();
      if (d >= rc || d <= 0.0) continue;
      const Vec<Dim> nrm = r / d;
      const double approach = (ps.velocity[i] - ps.velocity[j]).dot(nrm);
      if (approach <= 0.0) continue;
      const double share = ps.kind[j] == ParticleKind::Fluid ? 0.5 : 1.0;  // equal mass, or a rigid wall
      du -= (share * (1.0 + e) * approach) * nrm;
    }
    grad[i] = du;
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    ps.velocity[i] += grad[i];
    ps.position[i] += dt * grad[i];
  }
}

template <int Dim>
StepReport Simulation<Dim>::Impl::step(double dt_cap) {
  const auto t0 = Clock::now();
  const NumericsConfig& num = setup.numerics;
  const double rho = setup.material.density;
  const double nu = setup.material.kinematic_viscosity;
  StepReport rep;

  TimeStepLimits lim;
  const double vmax = max_fluid_speed();
  if (vmax > 0.0) lim.courant = num.courant * l0 / vmax;
  if (nu > 0.0) lim.viscous = num.viscous_number * l0 * l0 / nu;
  lim.max_dt = num.max_dt;
  const double dt = std::min(lim.chosen(), dt_cap);
  if (!(dt >= num.min_dt))
    throw std::runtime_error("time step " + std::to_string(dt) + " s fell below numerics.min_dt (max speed " +
                             std::to_string(vmax) + " m/s)");

  // 1. Explicit part: viscosity (skipped when nu = 0) and gravity.
  if (nu > 0.0) {
    if (list.stale(ps.position, skin)) {
      refresh_list(true);
      rep.neighbor_rebuild = true;
    }
    cache.update(list, ps.position, nullptr, &k_laplacian, nullptr);
    laplacian_fluid(list, cache.w_laplacian, ps.kind, ps.velocity, laplacian_coef, lap_u);
  }
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(n) >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] == ParticleKind::Fluid) {
      Vec<Dim> a = gravity;
      if (nu > 0.0) a += nu * lap_u[i];
      ps.velocity[i] += dt * a;
    } else if (ps.wall_group[i] >= 0) {
      ps.velocity[i] = group_velocity[static_cast<std::size_t>(ps.wall_group[i])];
    }
    ps.position[i] += dt * ps.velocity[i];
  }

  // 2. Number density and free surface at the predicted positions.
  if (list.stale(ps.position, skin)) {
    refresh_list(true);
    rep.neighbor_rebuild = true;
  }
  compute_surface_and_density();
  rep.surface_particles = static_cast<std::size_t>(std::count(ps.free_surface.begin(), ps.free_surface.end(), 1));

  // 3. Pressure Poisson equation.
  const auto t_ppe = Clock::now();
  const double n0 = ref_density.n0;
  source.resize(n);
  if (num.ppe_source == PpeSource::MixedDivergence)
    divergence_mps(list, cache, cache.w_density, ps.kind, ps.velocity, n0, divergence);
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(n) >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    const double dev = (ps.number_density[i] - n0) / n0;
    if (num.ppe_source == PpeSource::NumberDensity)
      source[i] = num.ppe_relaxation * rho / (dt * dt) * dev;
    else
      source[i] = -rho / dt * divergence[i] + num.mixed_source_gamma * rho / (dt * dt) * dev;
  }
  assemble_ppe(list, cache.w_laplacian, ps.kind, ps.free_surface, source, ps.pressure, laplacian_coef,
               num.compressibility * rho / (dt * dt), ppe);
  const SolveStats stats = solver->solve(ppe.matrix, ppe.rhs, ppe.solution);
  if (!stats.converged) throw std::runtime_error(stats.message);
  rep.ppe_iterations = stats.iterations;
  rep.ppe_residual = stats.residual;
  rep.ppe_unknowns = ppe.particle_of.size();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(n) >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    const int u = ppe.unknown_of[i];
    double p = u >= 0 ? ppe.solution[u] : 0.0;
    if (num.clip_negative_pressure && p < 0.0) p = 0.0;
    ps.pressure[i] = p;
  }
  rep.seconds_ppe = seconds_since(t_ppe);

  // 4. Pressure gradient and correction of the fluid.
  const GradientReference reference = num.gradient_reference == PressureReference::Minimum
                                          ? GradientReference::MinimumPressure
                                          : GradientReference::OwnPressure;
  if (num.gradient == GradientScheme::Symmetric) {
    volume_density(list, cache.w_gradient, k_gradient.self_value(), volume_n);
    SymmetricGradientOptions opt;
    opt.fallback = num.gradient_fallback;
    opt.reference = reference;
    opt.min_det_ratio = num.fallback_det_ratio;
    opt.fallback_n0 = ref_density.n0;
    rep.gradient_fallbacks = gradient_symmetric(list, cache, cache.w_gradient, cache.w_density, ps.kind, ps.pressure,
                                                volume_n, opt, is_fluid, grad);
  } else {
    gradient_mps(list, cache, cache.w_gradient, ps.kind, ps.pressure, ref_gradient.n0,
                 reference, is_fluid, grad);
  }
  if (!group_force.empty()) compute_wall_forces();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(n) >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid[i]) continue;
    const Vec<Dim> du = (-dt / rho) * grad[i];
    ps.velocity[i] += du;
    ps.position[i] += dt * du;
  }
  if (num.collision) collide(dt);

  time += dt;
  ++steps;
  rep.step = steps;
  rep.time = time;
  rep.dt = dt;
  rep.max_speed = max_fluid_speed();
  rep.seconds_total = seconds_since(t0);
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
  TimeStepLimits lim;
  const auto& num = impl_->setup.numerics;
  const double vmax = impl_->max_fluid_speed();
  const double nu = impl_->setup.material.kinematic_viscosity;
  if (vmax > 0.0) lim.courant = num.courant * impl_->l0 / vmax;
  if (nu > 0.0) lim.viscous = num.viscous_number * impl_->l0 * impl_->l0 / nu;
  lim.max_dt = num.max_dt;
  return lim;
}

template <int Dim>
HealthCheck Simulation<Dim>::check_health() const {
  const auto& ps = impl_->ps;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    if (!ps.position[i].allFinite() || !ps.velocity[i].allFinite() || !std::isfinite(ps.pressure[i]))
      return {false, "non-finite state (NaN or Inf) at particle " + std::to_string(ps.id[i])};
    for (int d = 0; d < Dim; ++d)
      if (ps.position[i][d] < impl_->domain_lo[d] || ps.position[i][d] > impl_->domain_hi[d])
        return {false, "particle " + std::to_string(ps.id[i]) + " left the domain"};
  }
  return {};
}

template <int Dim>
const ParticleSet<Dim>& Simulation<Dim>::particles() const {
  return impl_->ps;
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
  return impl_->l0;
}
template <int Dim>
double Simulation<Dim>::reference_density() const {
  return impl_->ref_density.n0;
}

template <int Dim>
void Simulation<Dim>::set_gravity(const Vec3& g) {
  for (double v : g)
    if (!std::isfinite(v)) throw std::invalid_argument("gravity: components must be finite");
  impl_->setup.gravity = g;
  impl_->gravity = to_vec<Dim>(g);
}

template <int Dim>
void Simulation<Dim>::set_viscosity(double nu) {
  if (!(nu >= 0.0) || !std::isfinite(nu))
    throw std::invalid_argument("material.kinematic_viscosity: must be >= 0, got " + std::to_string(nu));
  impl_->setup.material.kinematic_viscosity = nu;
}

template <int Dim>
void Simulation<Dim>::set_courant(double c) {
  if (!(c > 0.0 && c <= 1.0)) throw std::invalid_argument("numerics.courant: must be in (0, 1], got " + std::to_string(c));
  impl_->setup.numerics.courant = c;
}

template <int Dim>
void Simulation<Dim>::set_max_dt(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("numerics.max_dt: must be positive, got " + std::to_string(dt));
  impl_->setup.numerics.max_dt = dt;
}

template <int Dim>
void Simulation<Dim>::set_numerics(const NumericsConfig& n) {
  const auto& old = impl_->setup.numerics;
  auto same = [](const KernelSpec& a, const KernelSpec& b) { return a.type == b.type && a.radius == b.radius; };
  if (!same(n.density_kernel, old.density_kernel) || !same(n.laplacian_kernel, old.laplacian_kernel) ||
      !same(n.gradient_kernel, old.gradient_kernel) || n.neighbor_skin != old.neighbor_skin)
    throw std::invalid_argument("numerics: kernels, radii and neighbor_skin cannot change during a run");
  if (!(n.courant > 0.0 && n.courant <= 1.0)) throw std::invalid_argument("numerics.courant: must be in (0, 1]");
  if (!(n.max_dt > 0.0)) throw std::invalid_argument("numerics.max_dt: must be positive");
  if (!(n.solver_tolerance > 0.0)) throw std::invalid_argument("numerics.solver_tolerance: must be positive");
  const bool solver_changed = n.solver != old.solver || n.solver_tolerance != old.solver_tolerance ||
                              n.solver_max_iterations != old.solver_max_iterations;
  impl_->setup.numerics = n;
  if (solver_changed) impl_->solver = make_pressure_solver(n.solver, n.solver_tolerance, n.solver_max_iterations);
}

template <int Dim>
void Simulation<Dim>::set_wall_velocity(const std::string& group, const Vec3& v) {
  const int g = impl_->ps.group_index(group);
  if (g < 0) throw std::invalid_argument("wall group '" + group + "' does not exist");
  for (double c : v)
    if (!std::isfinite(c)) throw std::invalid_argument("wall velocity: components must be finite");
  impl_->group_velocity[static_cast<std::size_t>(g)] = to_vec<Dim>(v);
}

template <int Dim>
std::vector<Vec<Dim>> Simulation<Dim>::wall_forces() const {
  return impl_->group_force;
}

template <int Dim>
double Simulation<Dim>::min_pair_distance() const {
  const auto& ps = impl_->ps;
  const auto& list = impl_->list;
  const auto& idx = list.indices();
  double m2 = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : m2) schedule(static) if(static_cast<std::size_t>(ps.size()) >= kParallelMinItems)
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      if (ps.kind[j] == ParticleKind::Dummy) continue;
      m2 = std::min(m2, (ps.position[j] - ps.position[i]).squaredNorm());
    }
  }
  return std::sqrt(m2) / impl_->l0;
}

template <int Dim>
double Simulation<Dim>::kinetic_energy() const {
  const auto& ps = impl_->ps;
  const double m = impl_->setup.material.density * std::pow(impl_->l0, Dim);
  double e = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.kind[i] == ParticleKind::Fluid) e += 0.5 * m * ps.velocity[i].squaredNorm();
  return e;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace smps
