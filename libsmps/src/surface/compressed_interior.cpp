#include "smps/surface/compressed_interior.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t CompressedInteriorSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t surface = rule_->detect(in, flag);
  const std::size_t np = in.pairs.list().size();
  return surface - parallel_sum<std::size_t>(np, [&](std::size_t i) -> std::size_t {
           if (!flag[i] || in.kind[i] != ParticleKind::Fluid || !(in.number_density[i] > n0_) ||
               neighbors_within_density_radius(in, i) >= count_limit_)
             return 0;
           flag[i] = 0;
           return 1;
         });
}

template class CompressedInteriorSurface<2>;
template class CompressedInteriorSurface<3>;

}  // namespace smps
