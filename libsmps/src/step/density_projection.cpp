#include "smps/step/density_projection.hpp"

#include <utility>

#include "smps/operators/number_density.hpp"

namespace smps {

template <int Dim>
NumericsConfig DensityProjection<Dim>::projection_numerics(NumericsConfig num) {
  num.ppe_source = PpeSource::NumberDensity;
  num.ppe_relaxation = num.position_correction_relaxation;
  num.compressibility = 0.0;
  num.surface_pressure = SurfacePressure::Zero;
  num.clip_negative_pressure = true;
  num.wall_pressure = WallPressure::Solved;
  num.density_kernel = num.gradient_kernel;
  return num;
}

template <int Dim>
DensityProjection<Dim>::DensityProjection(const NumericsConfig& num, const KernelSet& kernels, double l0)
    : enabled_(num.position_correction == PositionCorrection::DensityProjection),
      max_move_(num.position_correction_max * l0),
      volume_kernels_(projection_numerics(num), l0, Dim),
      surface_(num, kernels, l0),
      pressure_(projection_numerics(num), volume_kernels_, l0),
      gradient_(projection_numerics(num), kernels) {}

template <int Dim>
void DensityProjection<Dim>::apply(ParticleSet<Dim>& ps, Discretisation<Dim>& disc, int reorder_interval,
                                   double rho, double dt, StepReport& rep) {
  disc.refresh(ps, reorder_interval);
  // The solve starts from q = 0, not from the last step's q: the step then
  // depends on the particles alone, so a run restored from a checkpoint
  // goes on bit for bit.
  q_.assign(ps.size(), 0.0);
  surface_.apply(ps, ps.kind, disc);
  number_density(disc.pairs(), volume_kernels_.density, volume_density_);
  std::swap(ps.number_density, volume_density_);
  std::swap(ps.pressure, q_);
  StepReport projection_report;
  try {
    pressure_.apply(ps, ps.kind, disc, rho, nullptr, nullptr, dt, projection_report);
  } catch (...) {
    std::swap(ps.pressure, q_);
    std::swap(ps.number_density, volume_density_);
    throw;
  }
  gradient_.displace(ps, ps.kind, disc, rho, nullptr, dt, max_move_);
  std::swap(ps.pressure, q_);
  std::swap(ps.number_density, volume_density_);
  rep.seconds_ppe_assembly += projection_report.seconds_ppe_assembly;
  rep.seconds_ppe_solve += projection_report.seconds_ppe_solve;
}

template class DensityProjection<2>;
template class DensityProjection<3>;

}  // namespace smps
