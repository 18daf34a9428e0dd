#include "smps/operators/number_density.hpp"

#include <bit>

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void number_density(const PairGeometry<Dim>& pairs, const Kernel& kernel, std::vector<double>& n) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  n.resize(np);
  if (kernel.type() == KernelType::Rational) {
    // The rational weight of every listed pair, kept or zeroed by a mask
    // rather than a branch: about two listed pairs in three lie beyond the
    // density kernel's support, and a branch on that guesses wrong often.
    // Bit for bit what PairGeometry::weight gives (the same expressions; a
    // zeroed pair adds +0).
    const auto& idx = list.indices();
    const auto& x = pairs.positions();
    const double re = kernel.radius(), out2 = kernel.outside_squared();
    parallel_for(np, [&](std::size_t i) {
      double s = 0.0;
      const Vec<Dim> xi = x[i];
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const Vec<Dim> r = x[idx[k]] - xi;
        const double d2 = r.squaredNorm();
        const double d = std::sqrt(d2);
        const double w = re / d - 1.0;
        const bool keep = (d2 <= out2) & (d < re) & (w > 0.0);
        s += std::bit_cast<double>(std::bit_cast<std::uint64_t>(w) & (std::uint64_t(0) - std::uint64_t(keep)));
      }
      n[i] = s;
    });
    return;
  }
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
