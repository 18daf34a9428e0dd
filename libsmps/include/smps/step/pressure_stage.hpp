#pragma once
// Stage 3 of the step: the PPE. The scene's source gives b, plus the terms
// of neighbours whose pressure is known (surface particles at their
// Dirichlet value, dummies under hydrostatic extrapolation); the MPS
// Laplacian of the Laplacian kernel gives A (plus the artificial
// compressibility on its diagonal); the scene's solver gives p, warm-started
// from the last pressure; negative pressures are clipped if the scene asks.
// The system's layout is the one the solver asks for (ppe_assembly.hpp).
#include <memory>
#include <vector>

#include "smps/pressure/ppe_assembly.hpp"
#include "smps/pressure/ppe_source.hpp"
#include "smps/pressure/pressure_solver.hpp"
#include "smps/step/discretisation.hpp"
#include "smps/step/start_state.hpp"
#include "smps/step/step_report.hpp"
#include "smps/surface/surface_dirichlet.hpp"

namespace smps {

template <int Dim>
class PressureStage {
 public:
  PressureStage() = default;
  PressureStage(const NumericsConfig& numerics, const KernelSet& kernels, double l0);

  // rho g, for the Dirichlet values that depend on gravity
  // (SURFACE_HYDROSTATIC); zero = no gravity.
  void set_body_force(const Vec<Dim>& rho_g) { body_force_ = rho_g; }
  // mu = rho nu, for the viscous stress on the surface (SURFACE_VISCOUS_STRESS).
  void set_dynamic_viscosity(double mu) { dynamic_viscosity_ = mu; }

  // Whether apply() needs the start-of-step state.
  bool needs_start_state() const { return source_->needs_start_state(); }

  // Writes the particles' pressure. pressure_kinds and extrapolation: how
  // walls and dummies take part (step/wall_pressure.hpp). Throws
  // std::runtime_error when the solver fails.
  void apply(ParticleSet<Dim>& particles, const std::vector<ParticleKind>& pressure_kinds,
             const Discretisation<Dim>& disc, double density, const Vec<Dim>* extrapolation,
             const StartState<Dim>* start, double dt, StepReport& report);

 private:
  std::unique_ptr<PpeSourceTerm<Dim>> source_;
  std::unique_ptr<PressureSolver> solver_;
  std::unique_ptr<SurfaceDirichlet<Dim>> surface_;
  Vec<Dim> body_force_ = Vec<Dim>::Zero();  // rho g (Pa/m)
  double dynamic_viscosity_ = 0.0;           // Pa s
  double compressibility_ = 0.0;  // 1/Pa
  bool clip_negative_ = true;
  bool density_fallback_ = false;  // numerics.source_density_surface_fallback
  std::vector<double> b_, surface_value_;  // work arrays, reused
  std::vector<std::uint8_t> surface_cut_;
  PpeSystem ppe_;
  // The particles' ids in the order of the last assembly: a reorder changes
  // it, and with it the meaning of the unknowns of the wider layouts.
  std::vector<std::uint32_t> order_ids_;
  long particle_order_ = 0;
};

extern template class PressureStage<2>;
extern template class PressureStage<3>;

}  // namespace smps
