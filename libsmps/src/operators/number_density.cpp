#include "smps/operators/number_density.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void number_density(const PairGeometry<Dim>& pairs, const Kernel& kernel, std::vector<double>& n) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  n.resize(np);
  parallel_for(np, [&](std::size_t i) {
    double s = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) s += pairs.weight(kernel, i, k);
    n[i] = s;
  });
}

template <int Dim>
void volume_density(const PairGeometry<Dim>& pairs, const Kernel& kernel, double self_value, std::vector<double>& n) {
  number_density(pairs, kernel, n);
  for (auto& v : n) v += self_value;
}

template void number_density<2>(const PairGeometry<2>&, const Kernel&, std::vector<double>&);
template void number_density<3>(const PairGeometry<3>&, const Kernel&, std::vector<double>&);
template void volume_density<2>(const PairGeometry<2>&, const Kernel&, double, std::vector<double>&);
template void volume_density<3>(const PairGeometry<3>&, const Kernel&, double, std::vector<double>&);

}  // namespace smps
