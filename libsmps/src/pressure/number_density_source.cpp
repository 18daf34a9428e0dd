#include "smps/pressure/number_density_source.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void NumberDensitySource<Dim>::evaluate(const SourceInput<Dim>& in, std::vector<double>& source) {
  const std::size_t n = in.number_density.size();
  source.resize(n);
  const double rho = in.density, dt = in.dt;
  parallel_for(n, [&](std::size_t i) {
    const double dev = (in.number_density[i] - n0_) / n0_;
    source[i] = relaxation_ * rho / (dt * dt) * dev;
  });
}

template class NumberDensitySource<2>;
template class NumberDensitySource<3>;

}  // namespace smps
