#include "smps/operators/laplacian.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void laplacian_fluid(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                     const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  out.resize(np);
  const auto& idx = list.indices();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (kind[i] != ParticleKind::Fluid) continue;
    Vec<Dim> s = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
      s += pairs.weight(kernel, i, k) * (u[idx[k]] - u[i]);
    out[i] = coef * s;
  }
}

template void laplacian_fluid<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                                 const std::vector<Vec<2>>&, double, std::vector<Vec<2>>&);
template void laplacian_fluid<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                                 const std::vector<Vec<3>>&, double, std::vector<Vec<3>>&);

}  // namespace smps
