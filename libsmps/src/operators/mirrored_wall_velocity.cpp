#include "smps/operators/mirrored_wall_velocity.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void mirrored_wall_velocity(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                            const std::vector<Vec<Dim>>& u, std::vector<Vec<Dim>>& out) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  out.assign(u.begin(), u.end());
  const auto& idx = list.indices();
  parallel_for(np, [&](std::size_t i) {
    if (kind[i] != ParticleKind::Wall) return;
    Vec<Dim> sum = Vec<Dim>::Zero();
    double weight = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      if (kind[j] != ParticleKind::Fluid) continue;
      const double w = pairs.weight(kernel, i, k);
      sum += w * u[j];
      weight += w;
    }
    if (weight > 0.0) out[i] = 2.0 * u[i] - sum / weight;
  });
}

template void mirrored_wall_velocity<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                                        const std::vector<Vec<2>>&, std::vector<Vec<2>>&);
template void mirrored_wall_velocity<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                                        const std::vector<Vec<3>>&, std::vector<Vec<3>>&);

}  // namespace smps
