#include "smps/free_surface.hpp"

#include "smps/parallel.hpp"

namespace smps {

template <int Dim>
std::size_t detect_free_surface(const NeighborList<Dim>& list, const PairCache<Dim>& cache,
                                const std::vector<ParticleKind>& kind, const std::vector<double>& n,
                                const SurfaceCriteria& c, std::vector<std::uint8_t>& flag) {
  const std::size_t np = list.size();
  flag.assign(np, 0);
  const double n_limit = c.beta * c.n0;
  const double count_limit = c.neighbor_ratio * c.n0_neighbors;
  const double offset2 = c.centroid_offset * c.centroid_offset;
  std::size_t surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : surface) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (kind[i] == ParticleKind::Dummy) continue;
    bool on_surface = n[i] < n_limit;
    // The distribution tests apply to fluid only: a wall's neighbourhood is
    // one-sided by construction.
    if (!on_surface && c.rule == SurfaceRule::DensityAndDistribution && kind[i] == ParticleKind::Fluid) {
      int count = 0;
      double sw = 0.0;
      Vec<Dim> centroid = Vec<Dim>::Zero();
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        if (cache.dist[k] >= c.density_radius) continue;
        ++count;
        sw += cache.w_density[k];
        centroid += cache.w_density[k] * cache.rij[k];
      }
      on_surface = count < count_limit || (sw > 0.0 && (centroid / sw).squaredNorm() > offset2);
    }
    flag[i] = on_surface ? 1 : 0;
    surface += on_surface;
  }
  return surface;
}

template <int Dim>
std::size_t release_isolated_groups(const NeighborList<Dim>& list, const std::vector<double>& w,
                                    const std::vector<ParticleKind>& kind, std::size_t max_group_size,
                                    std::vector<std::uint8_t>& flag, std::vector<int>& group) {
  const std::size_t np = list.size();
  const auto& idx = list.indices();
  auto unknown = [&](std::size_t i) { return kind[i] != ParticleKind::Dummy && !flag[i]; };
  group.assign(np, -1);
  std::vector<std::uint32_t> members;
  std::size_t released = 0;
  int next = 0;
  for (std::size_t seed = 0; seed < np; ++seed) {
    if (!unknown(seed) || group[seed] >= 0) continue;
    // Flood fill one group, noting whether it touches a Dirichlet particle.
    members.clear();
    members.push_back(static_cast<std::uint32_t>(seed));
    group[seed] = next;
    bool anchored = false;
    for (std::size_t m = 0; m < members.size(); ++m) {
      const std::uint32_t i = members[m];
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        if (w[k] <= 0.0 || kind[j] == ParticleKind::Dummy) continue;
        if (flag[j]) {
          anchored = true;
        } else if (group[j] < 0) {
          group[j] = next;
          members.push_back(j);
        }
      }
      if (anchored && members.size() > max_group_size) break;  // nothing to release
    }
    if (!anchored && members.size() <= max_group_size) {
      for (std::uint32_t i : members) flag[i] = 1;
      released += members.size();
    } else if (anchored) {
      // Finish labelling so later seeds in this group are skipped.
      for (std::size_t m = 0; m < members.size(); ++m) {
        const std::uint32_t i = members[m];
        for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
          const std::uint32_t j = idx[k];
          if (w[k] > 0.0 && kind[j] != ParticleKind::Dummy && !flag[j] && group[j] < 0) {
            group[j] = next;
            members.push_back(j);
          }
        }
      }
    }
    ++next;
  }
  return released;
}

template std::size_t release_isolated_groups<2>(const NeighborList<2>&, const std::vector<double>&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, std::vector<int>&);
template std::size_t release_isolated_groups<3>(const NeighborList<3>&, const std::vector<double>&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, std::vector<int>&);

template std::size_t detect_free_surface<2>(const NeighborList<2>&, const PairCache<2>&,
                                            const std::vector<ParticleKind>&, const std::vector<double>&,
                                            const SurfaceCriteria&, std::vector<std::uint8_t>&);
template std::size_t detect_free_surface<3>(const NeighborList<3>&, const PairCache<3>&,
                                            const std::vector<ParticleKind>&, const std::vector<double>&,
                                            const SurfaceCriteria&, std::vector<std::uint8_t>&);

}  // namespace smps
