#include "smps/surface/spray_guard.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t SprayGuardSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  std::size_t surface = rule_->detect(in, flag);
  const std::size_t np = in.pairs.list().size();
#pragma omp parallel for schedule(static) reduction(+ : surface) if(np >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (flag[i] || in.kind[i] != ParticleKind::Fluid) continue;
    int count = 0;
    Pair<Dim> p;
    for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k)
      count += in.pairs.within(in.density, i, k, p) && p.d < in.density.radius();
    if (count < count_limit_) {
      flag[i] = 1;
      ++surface;
    }
  }
  return surface;
}

template class SprayGuardSurface<2>;
template class SprayGuardSurface<3>;

}  // namespace smps
