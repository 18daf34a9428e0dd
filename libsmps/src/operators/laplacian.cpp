#include "smps/operators/laplacian.hpp"

#include <algorithm>

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void laplacian_fluid(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                     const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  out.resize(np);
  const auto& idx = list.indices();
  parallel_for(np, [&](std::size_t i) {
    if (kind[i] != ParticleKind::Fluid) return;
    Vec<Dim> s = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k)
      s += pairs.weight(kernel, i, k) * (u[idx[k]] - u[i]);
    out[i] = coef * s;
  });
}

template <int Dim>
void laplacian_fluid_local(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                           const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out) {
  const double floor = 0.5 * (2.0 * Dim / coef);  // half the lattice's lambda n0
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  out.resize(np);
  parallel_for(np, [&](std::size_t i) {
    if (kind[i] != ParticleKind::Fluid) return;
    Vec<Dim> sum = Vec<Dim>::Zero();
    double second = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      Pair<Dim> p;
      if (!pairs.weighted(kernel, i, k, p)) continue;
      sum += p.w * (u[p.j] - u[i]);
      second += p.w * p.d * p.d;
    }
    out[i] = (2.0 * Dim / std::max(second, floor)) * sum;
  });
}

template void laplacian_fluid<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                                 const std::vector<Vec<2>>&, double, std::vector<Vec<2>>&);
template void laplacian_fluid<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                                 const std::vector<Vec<3>>&, double, std::vector<Vec<3>>&);

template void laplacian_fluid_local<2>(const PairGeometry<2>&, const Kernel&, const std::vector<ParticleKind>&,
                                       const std::vector<Vec<2>>&, double, std::vector<Vec<2>>&);
template void laplacian_fluid_local<3>(const PairGeometry<3>&, const Kernel&, const std::vector<ParticleKind>&,
                                       const std::vector<Vec<3>>&, double, std::vector<Vec<3>>&);

}  // namespace smps
