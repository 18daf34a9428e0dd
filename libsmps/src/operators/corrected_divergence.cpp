#include "smps/operators/corrected_divergence.hpp"

#include <cmath>

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void divergence_corrected(const PairGeometry<Dim>& pairs, const Kernel& kernel,
                          const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double n0,
                          double min_det_ratio, std::vector<double>& div) {
  const auto& list = pairs.list();
  const std::size_t np = list.size();
  div.assign(np, 0.0);
  const double coef = Dim / n0;
  parallel_for(np, [&](std::size_t i) {
    if (kind[i] == ParticleKind::Dummy) return;
    Mat<Dim> C, G;
    corrected_gradient_sums(pairs, kernel, i, u, [](std::uint32_t) { return true; }, C, G);
    div[i] = regular_moment(C, min_det_ratio) ? (G * C.inverse()).trace() : coef * G.trace();
  });
}

template void divergence_corrected<2>(const PairGeometry<2>&, const Kernel&,
                                      const std::vector<ParticleKind>&, const std::vector<Vec<2>>&, double, double,
                                      std::vector<double>&);
template void divergence_corrected<3>(const PairGeometry<3>&, const Kernel&,
                                      const std::vector<ParticleKind>&, const std::vector<Vec<3>>&, double, double,
                                      std::vector<double>&);

}  // namespace smps
