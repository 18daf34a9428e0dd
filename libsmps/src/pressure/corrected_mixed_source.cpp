#include "smps/pressure/corrected_mixed_source.hpp"

#include "smps/common/parallel.hpp"
#include "smps/operators/corrected_divergence.hpp"

namespace smps {

template <int Dim>
void CorrectedMixedSource<Dim>::evaluate(const SourceInput<Dim>& in, std::vector<double>& source) {
  divergence_corrected(in.pairs, laplacian_, in.kind, in.velocity, laplacian_n0_, min_det_ratio_,
                       divergence_);
  const std::size_t n = in.number_density.size();
  source.resize(n);
  const double rho = in.density, dt = in.dt;
  parallel_for(n, [&](std::size_t i) {
    const double dev = start_density_error(in, i, n0_);
    source[i] = -rho / dt * divergence_[i] + gamma_ * rho / (dt * dt) * dev;
  });
}

template class CorrectedMixedSource<2>;
template class CorrectedMixedSource<3>;

}  // namespace smps
