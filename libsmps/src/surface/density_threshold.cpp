#include "smps/surface/density_threshold.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t DensityThresholdSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t np = in.pairs.list().size();
  flag.assign(np, 0);
  std::size_t surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : surface) if(np >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (in.kind[i] == ParticleKind::Dummy) continue;
    const bool on_surface = below(in.number_density[i]);
    flag[i] = on_surface ? 1 : 0;
    surface += on_surface;
  }
  return surface;
}

template class DensityThresholdSurface<2>;
template class DensityThresholdSurface<3>;

}  // namespace smps
