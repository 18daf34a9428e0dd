#include "smps/surface/isolated_groups.hpp"

namespace smps {

template <int Dim>
std::size_t release_isolated_groups(const PairGeometry<Dim>& pairs, const Kernel& laplacian,
                                    const std::vector<ParticleKind>& kind, std::size_t max_group_size,
                                    std::vector<std::uint8_t>& flag, GroupScratch& scratch) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  const auto& idx = list.indices();
  auto unknown = [&](std::size_t i) { return kind[i] != ParticleKind::Dummy && !flag[i]; };
  std::vector<int>& group = scratch.group;
  std::vector<std::uint32_t>& members = scratch.members;
  group.assign(np, -1);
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
        if (kind[j] == ParticleKind::Dummy || pairs.weight(laplacian, i, k) <= 0.0) continue;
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
          if (kind[j] != ParticleKind::Dummy && !flag[j] && group[j] < 0 && pairs.weight(laplacian, i, k) > 0.0) {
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

template std::size_t release_isolated_groups<2>(const PairGeometry<2>&, const Kernel&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, GroupScratch&);
template std::size_t release_isolated_groups<3>(const PairGeometry<3>&, const Kernel&,
                                                const std::vector<ParticleKind>&, std::size_t,
                                                std::vector<std::uint8_t>&, GroupScratch&);

}  // namespace smps
