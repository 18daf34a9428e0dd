#include "smps/surface/hydrostatic_surface_pressure.hpp"

#include <algorithm>

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void HydrostaticSurfacePressure<Dim>::values(const SurfaceDirichletInput<Dim>& in, std::vector<double>& value) {
  const std::size_t n = in.kind.size();
  value.assign(n, 0.0);
  if (!in.body_force) return;  // no gravity: p = 0 on the surface
  const Vec<Dim>& rho_g = *in.body_force;
  parallel_for(n, [&](std::size_t i) {
    if (!in.surface[i] || in.kind[i] != ParticleKind::Fluid) return;
    Vec<Dim> centroid = Vec<Dim>::Zero();
    for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k) {
      Pair<Dim> p;
      if (in.pairs.weighted(in.density, i, k, p) && in.kind[p.j] != ParticleKind::Dummy) centroid += p.w * p.r;
    }
    const double c = centroid.norm();
    if (!(c > 0.0)) return;  // alone: the interface is all around
    const Vec<Dim> outward = -centroid / c;
    value[i] = offset_ * std::max(0.0, -rho_g.dot(outward));
  });
}

template class HydrostaticSurfacePressure<2>;
template class HydrostaticSurfacePressure<3>;

}  // namespace smps
