#include "smps/step/start_state.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void StartState<Dim>::compute(const ParticleSet<Dim>& ps, const Discretisation<Dim>& disc) {
  // One pass over the pairs at the start-of-step positions (the other
  // stages read the pairs at the predicted ones).
  const auto& list = disc.list();
  const Kernel& w = disc.kernels().density;
  const double coef = Dim / disc.kernels().ref_density.n0;
  const auto& idx = list.indices();
  const std::size_t n = ps.size();
  number_density.resize(n);
  divergence.resize(n);
  parallel_for(n, [&](std::size_t i) {
    double sum_w = 0.0, div = 0.0;
    if (ps.kind[i] != ParticleKind::Dummy) {
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        const Vec<Dim> r = ps.position[j] - ps.position[i];
        const double d = r.norm();
        const double wk = w.value(d);
        if (wk <= 0.0) continue;
        sum_w += wk;
        div += (ps.velocity[j] - ps.velocity[i]).dot(r) * wk / (d * d);
      }
    }
    number_density[i] = sum_w;
    divergence[i] = coef * div;
  });
}

template struct StartState<2>;
template struct StartState<3>;

}  // namespace smps
