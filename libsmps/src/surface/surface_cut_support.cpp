#include "smps/surface/surface_cut_support.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void mark_surface_cut_support(const PairGeometry<Dim>& pairs, const Kernel& kernel,
                              const std::vector<ParticleKind>& kind, const std::vector<std::uint8_t>& free_surface,
                              std::vector<std::uint8_t>& cut) {
  const auto& list = pairs.list();
  const auto& idx = list.indices();
  const std::size_t np = list.size();
  cut.resize(np);
  parallel_for(np, [&](std::size_t i) {
    std::uint8_t c = 0;
    if (kind[i] == ParticleKind::Fluid) {
      c = free_surface[i];
      Pair<Dim> p;
      for (std::uint32_t k = list.begin(i); k < list.end(i) && !c; ++k) {
        const std::uint32_t j = idx[k];
        if (kind[j] == ParticleKind::Fluid && free_surface[j] && pairs.weighted(kernel, i, k, p)) c = 1;
      }
    }
    cut[i] = c;
  });
}

template void mark_surface_cut_support<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                                          const std::vector<std::uint8_t>&, std::vector<std::uint8_t>&);
template void mark_surface_cut_support<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                                          const std::vector<std::uint8_t>&, std::vector<std::uint8_t>&);

}  // namespace smps
