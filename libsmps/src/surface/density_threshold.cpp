#include "smps/surface/density_threshold.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t DensityThresholdSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t np = in.pairs.list().size();
  flag.assign(np, 0);
  return parallel_sum<std::size_t>(np, [&](std::size_t i) -> std::size_t {
    if (in.kind[i] == ParticleKind::Dummy) return 0;
    const bool on_surface = below(in.number_density[i]);
    flag[i] = on_surface ? 1 : 0;
    return on_surface;
  });
}

template class DensityThresholdSurface<2>;
template class DensityThresholdSurface<3>;

}  // namespace smps
