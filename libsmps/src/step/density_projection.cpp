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
DensityProjection<Dim>::DensityProjection(const NumericsConfig& num, const KernelSet& kernels, double l0) {
  if (num.position_correction != PositionCorrection::DensityProjection) return;
  const NumericsConfig own = projection_numerics(num);
  KernelSet volume_kernels(own, l0, Dim);
  PressureStage<Dim> pressure(own, volume_kernels, l0);
  parts_.reset(new Parts{num.position_correction_max * l0, std::move(volume_kernels),
                         DensityAndSurface<Dim>(num, kernels, l0), std::move(pressure), Correction<Dim>(own, kernels),
                         {}, {}});
}

template <int Dim>
void DensityProjection<Dim>::apply(ParticleSet<Dim>& ps, Discretisation<Dim>& disc, int reorder_interval,
                                   double rho, double dt, StepReport& rep) {
  Parts& m = *parts_;
  disc.refresh(ps, reorder_interval);
  // The solve starts from q = 0, not from the last step's q: the step then
  // depends on the particles alone, so a run restored from a checkpoint
  // goes on bit for bit.
  m.q.assign(ps.size(), 0.0);
  m.surface.apply(ps, ps.kind, disc);
  number_density(disc.pairs(), m.volume_kernels.density, m.volume_density);
  std::swap(ps.number_density, m.volume_density);
  std::swap(ps.pressure, m.q);
  StepReport projection_report;
  try {
    m.pressure.apply(ps, ps.kind, disc, rho, nullptr, nullptr, dt, projection_report);
  } catch (...) {
    std::swap(ps.pressure, m.q);
    std::swap(ps.number_density, m.volume_density);
    throw;
  }
  m.gradient.displace(ps, ps.kind, disc, rho, nullptr, dt, m.max_move);
  std::swap(ps.pressure, m.q);
  std::swap(ps.number_density, m.volume_density);
  rep.seconds_ppe_assembly += projection_report.seconds_ppe_assembly;
  rep.seconds_ppe_solve += projection_report.seconds_ppe_solve;
}

template class DensityProjection<2>;
template class DensityProjection<3>;

}  // namespace smps
