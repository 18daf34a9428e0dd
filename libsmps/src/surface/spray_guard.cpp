#include "smps/surface/spray_guard.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t SprayGuardSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t surface = rule_->detect(in, flag);
  const std::size_t np = in.pairs.list().size();
  return surface + parallel_sum<std::size_t>(np, [&](std::size_t i) -> std::size_t {
    if (flag[i] || in.kind[i] != ParticleKind::Fluid || neighbors_within_density_radius(in, i) >= count_limit_)
      return 0;
    flag[i] = 1;
    return 1;
  });
}

template class SprayGuardSurface<2>;
template class SprayGuardSurface<3>;

}  // namespace smps
