#include "smps/pressure/error_compensating_source.hpp"

#include <cmath>

#include "smps/common/parallel.hpp"
#include "smps/operators/divergence.hpp"

namespace smps {

template <int Dim>
void ErrorCompensatingSource<Dim>::evaluate(const SourceInput<Dim>& in, std::vector<double>& source) {
  divergence_mps(in.pairs, kernel_, in.kind, in.velocity, n0_, divergence_);
  const std::size_t n = in.number_density.size();
  source.resize(n);
  const double rho = in.density, dt = in.dt;
  const auto& divk = *in.start_divergence;
  parallel_for(n, [&](std::size_t i) {
    const double dev = start_density_error(in, i, density_n0_);
    const double alpha1 = std::abs(dev);
    const double alpha2 = std::abs(dt * divk[i]);
    source[i] = -rho / dt * divergence_[i] - alpha1 * rho / dt * divk[i] + alpha2 * rho / (dt * dt) * dev;
  });
}

template class ErrorCompensatingSource<2>;
template class ErrorCompensatingSource<3>;

}  // namespace smps
