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
    Mat<Dim> C = Mat<Dim>::Zero(), G = Mat<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      Pair<Dim> p;
      if (!pairs.weighted(kernel, i, k, p)) continue;
      const Vec<Dim> a = (p.w / (p.d * p.d)) * p.r;
      C.noalias() += a * p.r.transpose();
      G.noalias() += (u[p.j] - u[i]) * a.transpose();
    }
    const double mean = C.trace() / Dim;
    const bool regular = mean > 0.0 && C.determinant() >= min_det_ratio * std::pow(mean, Dim);
    div[i] = regular ? (G * C.inverse()).trace() : coef * G.trace();
  });
}

template void divergence_corrected<2>(const PairGeometry<2>&, const Kernel&,
                                      const std::vector<ParticleKind>&, const std::vector<Vec<2>>&, double, double,
                                      std::vector<double>&);
template void divergence_corrected<3>(const PairGeometry<3>&, const Kernel&,
                                      const std::vector<ParticleKind>&, const std::vector<Vec<3>>&, double, double,
                                      std::vector<double>&);

}  // namespace smps
