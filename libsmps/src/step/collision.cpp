#include "smps/step/collision.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void Collision<Dim>::apply(ParticleSet<Dim>& ps, const NeighborList<Dim>& list, double rc, double e, double dt) {
  const auto& idx = list.indices();
  const std::size_t n = ps.size();
  du_.resize(n);
  parallel_for(n, [&](std::size_t i) {
    if (ps.kind[i] != ParticleKind::Fluid) return;
    Vec<Dim> du = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      const Vec<Dim> r = ps.position[j] - ps.position[i];
      const double d = r.norm();
      if (d >= rc || d <= 0.0) continue;
      const Vec<Dim> nrm = r / d;
      const double approach = (ps.velocity[i] - ps.velocity[j]).dot(nrm);
      if (approach <= 0.0) continue;
      const double share = ps.kind[j] == ParticleKind::Fluid ? 0.5 : 1.0;  // equal mass, or a rigid wall
      du -= (share * (1.0 + e) * approach) * nrm;
    }
    du_[i] = du;
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    ps.velocity[i] += du_[i];
    ps.position[i] += dt * du_[i];
  }
}

template class Collision<2>;
template class Collision<3>;

}  // namespace smps
