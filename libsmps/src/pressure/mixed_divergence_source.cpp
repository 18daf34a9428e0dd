#include "smps/pressure/mixed_divergence_source.hpp"

#include "smps/common/parallel.hpp"
#include "smps/operators/divergence.hpp"

namespace smps {

template <int Dim>
void MixedDivergenceSource<Dim>::evaluate(const SourceInput<Dim>& in, std::vector<double>& source) {
  divergence_mps(in.pairs, kernel_, in.kind, in.velocity, n0_, divergence_);
  const std::size_t n = in.number_density.size();
  source.resize(n);
  const double rho = in.density, dt = in.dt;
  parallel_for(n, [&](std::size_t i) {
    const double dev = start_density_error(in, i, density_n0_);
    source[i] = -rho / dt * divergence_[i] + gamma_ * rho / (dt * dt) * dev;
  });
}

template class MixedDivergenceSource<2>;
template class MixedDivergenceSource<3>;

}  // namespace smps
