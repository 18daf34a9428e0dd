#include "smps/operators/divergence.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void divergence_mps(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                    const std::vector<Vec<Dim>>& u, double n0,
                    std::vector<double>& div) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  div.resize(np);
  const double coef = Dim / n0;
  parallel_for(np, [&](std::size_t i) {
    if (kind[i] == ParticleKind::Dummy) return;
    double s = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      Pair<Dim> p;
      if (!pairs.weighted(kernel, i, k, p)) continue;
      s += (u[p.j] - u[i]).dot(p.r) * p.w / (p.d * p.d);
    }
    div[i] = coef * s;
  });
}

template void divergence_mps<2>(const PairGeometry<2>&, const Kernel&,
                                const std::vector<ParticleKind>&, const std::vector<Vec<2>>&, double,
                                std::vector<double>&);
template void divergence_mps<3>(const PairGeometry<3>&, const Kernel&,
                                const std::vector<ParticleKind>&, const std::vector<Vec<3>>&, double,
                                std::vector<double>&);

}  // namespace smps
