#include "smps/step/pressure_stage.hpp"

#include <chrono>
#include <stdexcept>

#include "smps/common/parallel.hpp"
#include "smps/pressure/known_neighbors.hpp"
#include "smps/surface/surface_cut_support.hpp"

namespace smps {

template <int Dim>
PressureStage<Dim>::PressureStage(const NumericsConfig& num, const KernelSet& kernels, double l0)
    : source_(make_ppe_source<Dim>(num, kernels)),
      solver_(make_pressure_solver(num.solver, num.solver_tolerance, num.solver_max_iterations)),
      surface_(make_surface_dirichlet<Dim>(num, l0)),
      compressibility_(num.compressibility),
      clip_negative_(num.clip_negative_pressure),
      density_fallback_(num.source_density_surface_fallback) {}

template <int Dim>
void PressureStage<Dim>::apply(ParticleSet<Dim>& ps, const std::vector<ParticleKind>& kinds,
                               const Discretisation<Dim>& disc, double rho, const Vec<Dim>* extrapolation,
                               const StartState<Dim>* start, double dt, StepReport& rep) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const PairGeometry<Dim> pairs = disc.pairs();
  SourceInput<Dim> in{pairs, kinds, ps.velocity, ps.number_density, rho, dt};
  if (start) {
    in.start_density = &start->number_density;
    in.start_divergence = &start->divergence;
    if (density_fallback_ && !start->density_kernel_density.empty()) {
      mark_surface_cut_support(pairs, disc.kernels().source_density, kinds, ps.free_surface, surface_cut_);
      in.fallback.where = &surface_cut_;
      in.fallback.start_density = &start->density_kernel_density;
      in.fallback.n0 = disc.kernels().ref_density.n0;
    }
  }
  source_->evaluate(in, b_);
  const bool surface_zero = surface_->all_zero();
  if (!surface_zero) {
    SurfaceDirichletInput<Dim> surface_in{pairs, disc.kernels().density, kinds, ps.free_surface, ps.pressure};
    if (body_force_.squaredNorm() > 0.0) surface_in.body_force = &body_force_;
    surface_in.velocity = &ps.velocity;
    surface_in.dynamic_viscosity = dynamic_viscosity_;
    surface_in.lattice_neighbors = disc.kernels().ref_density.neighbors;
    surface_->values(surface_in, surface_value_);
  }
  KnownNeighbors<Dim> known{pairs, disc.kernels().laplacian, kinds, ps.free_surface};
  known.surface_value = surface_zero ? nullptr : &surface_value_;
  known.dummy_gradient = extrapolation;
  known.coef = disc.kernels().laplacian_coef;
  add_known_neighbor_terms(known, b_);

  const PpeLayout layout = solver_->layout();
  if (layout != PpeLayout::Reduced && order_ids_ != ps.id) {
    order_ids_ = ps.id;
    ++particle_order_;
  }
  assemble_ppe(pairs, disc.kernels().laplacian, kinds, ps.free_surface, b_, ps.pressure, disc.kernels().laplacian_coef,
               compressibility_ * rho / (dt * dt), ppe_, layout, particle_order_);
  const auto t1 = Clock::now();
  const SolveStats stats = solver_->solve(ppe_.matrix, ppe_.rhs, ppe_.solution);
  rep.seconds_ppe_assembly = std::chrono::duration<double>(t1 - t0).count();
  rep.seconds_ppe_solve = std::chrono::duration<double>(Clock::now() - t1).count();
  rep.ppe_setup = stats.setup;
  if (!stats.converged) throw std::runtime_error(stats.message);
  rep.ppe_iterations = stats.iterations;
  rep.ppe_residual = stats.residual;
  rep.ppe_unknowns = static_cast<std::size_t>(ppe_.matrix.rows);
  const std::size_t n = ps.size();
  parallel_for(n, [&](std::size_t i) {
    // (the wider layouts carry surface particles as unknowns that come out 0)
    const int u = ps.free_surface[i] ? -1 : ppe_.unknown_of[i];
    double p = u >= 0 ? ppe_.solution[u] : (surface_zero || !ps.free_surface[i] ? 0.0 : surface_value_[i]);
    if (clip_negative_ && p < 0.0) p = 0.0;
    ps.pressure[i] = p;
  });
}

template class PressureStage<2>;
template class PressureStage<3>;

}  // namespace smps
