#include "smps/step/density_and_surface.hpp"

#include <algorithm>

#include "smps/operators/number_density.hpp"

namespace smps {

template <int Dim>
DensityAndSurface<Dim>::DensityAndSurface(const NumericsConfig& num, const KernelSet& kernels, double l0)
    : detector_(make_surface_detector<Dim>(num, kernels, l0)),
      spray_limit_(2 * static_cast<std::size_t>(kernels.ref_laplacian.neighbors)) {}

template <int Dim>
std::size_t DensityAndSurface<Dim>::apply(ParticleSet<Dim>& ps, const std::vector<ParticleKind>& pressure_kinds,
                                          Discretisation<Dim>& disc) {
  disc.use_positions(ps.position);
  const PairGeometry<Dim> pairs = disc.pairs();
  number_density(pairs, disc.kernels().density, ps.number_density);
  detector_->detect({pairs, disc.kernels().density, ps.kind, ps.number_density}, ps.free_surface);
  release_isolated_groups(pairs, disc.kernels().laplacian, pressure_kinds, spray_limit_, ps.free_surface, scratch_);
  return static_cast<std::size_t>(std::count(ps.free_surface.begin(), ps.free_surface.end(), 1));
}

template class DensityAndSurface<2>;
template class DensityAndSurface<3>;

}  // namespace smps
