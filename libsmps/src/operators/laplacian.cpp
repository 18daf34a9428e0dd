#include "smps/operators/laplacian.hpp"

#include <algorithm>

#include "smps/common/parallel.hpp"

namespace smps {

namespace {

// sum_j w_ij (u_j - u_i) of every fluid particle, scaled by coef (the
// standard form) or by 2d over the particle's own second moment, not below
// `floor` (the local form).
template <int Dim, bool Local>
void viscous_pair_sums(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                       const std::vector<Vec<Dim>>& u, double coef, double floor, std::vector<Vec<Dim>>& out) {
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
      if constexpr (Local) second += p.w * p.d * p.d;
    }
    if constexpr (Local)
      out[i] = (2.0 * Dim / std::max(second, floor)) * sum;
    else
      out[i] = coef * sum;
  });
}

}  // namespace

template <int Dim>
void laplacian_fluid(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                     const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out) {
  viscous_pair_sums<Dim, false>(pairs, kernel, kind, u, coef, 0.0, out);
}

template <int Dim>
void laplacian_fluid_local(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                           const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out) {
  const double floor = 0.5 * (2.0 * Dim / coef);  // half the lattice's lambda n0
  viscous_pair_sums<Dim, true>(pairs, kernel, kind, u, coef, floor, out);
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
