#include "smps/surface/distribution_surface.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t DistributionSurface<Dim>::detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) {
  const std::size_t np = in.pairs.list().size();
  flag.assign(np, 0);
  const double offset2 = c_.centroid_offset * c_.centroid_offset;
  std::size_t surface = 0;
  // Fluid first: a wall's test below reads its fluid neighbours' flags.
  parallel_region(threads_for(np), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (in.kind[i] != ParticleKind::Fluid) continue;
      double sw = 0.0;
      Vec<Dim> centroid = Vec<Dim>::Zero();
      for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k) {
        Pair<Dim> p;
        if (!in.pairs.within(in.density, i, k, p) || p.d >= in.density.radius()) continue;
        if (in.kind[p.j] == ParticleKind::Wall && dry_wall_.below(in.number_density[p.j])) continue;
        const double w = in.density.value(p.d);
        sw += w;
        centroid += w * p.r;
      }
      flag[i] = (!(sw > 0.0) || (centroid / sw).squaredNorm() > offset2) ? 1 : 0;
    }
  });
  parallel_region(threads_for(np), [&] {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (in.kind[i] != ParticleKind::Wall || !wall_density_.below(in.number_density[i])) continue;
      bool wetted = false, at_surface = false;
      for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i) && !at_surface; ++k) {
        Pair<Dim> p;
        if (in.kind[in.pairs.list().indices()[k]] != ParticleKind::Fluid) continue;
        if (!in.pairs.within(in.density, i, k, p) || p.d >= in.density.radius()) continue;
        wetted = true;
        at_surface = flag[p.j] != 0;
      }
      flag[i] = (!wetted || at_surface) ? 1 : 0;
    }
  });
  for (std::size_t i = 0; i < np; ++i) surface += flag[i];
  return surface;
}

template class DistributionSurface<2>;
template class DistributionSurface<3>;

}  // namespace smps
