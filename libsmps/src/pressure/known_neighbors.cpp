#include "smps/pressure/known_neighbors.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void add_known_neighbor_terms(const KnownNeighbors<Dim>& in, std::vector<double>& b) {
  if (!in.surface_value && !in.dummy_gradient) return;
  const auto& list = in.pairs.list();
  const std::size_t n = in.kind.size();
  parallel_for(n, [&](std::size_t i) {
    if (in.kind[i] == ParticleKind::Dummy || in.surface[i]) return;
    double extra = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      Pair<Dim> p;
      if (!in.pairs.weighted(in.laplacian, i, k, p)) continue;
      if (in.kind[p.j] == ParticleKind::Dummy) {
        if (in.dummy_gradient) extra += p.w * in.dummy_gradient->dot(p.r);
      } else if (in.surface[p.j] && in.surface_value) {
        extra += p.w * (*in.surface_value)[p.j];
      }
    }
    b[i] += in.coef * extra;
  });
}

template void add_known_neighbor_terms<2>(const KnownNeighbors<2>&, std::vector<double>&);
template void add_known_neighbor_terms<3>(const KnownNeighbors<3>&, std::vector<double>&);

}  // namespace smps
