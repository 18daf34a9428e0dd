#include "smps/step/start_state.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
void StartState<Dim>::compute(const ParticleSet<Dim>& ps, const Discretisation<Dim>& disc) {
  // One pass over the pairs at the start-of-step positions (the other
  // stages read the pairs at the predicted ones).
  const auto& list = disc.list();
  // The divergence with the density kernel, the number density with the
  // source density kernel (the same one unless the scene sets it apart).
  const Kernel& w = disc.kernels().density;
  const Kernel& ws = disc.kernels().source_density;
  const bool same = ws.type() == w.type() && ws.radius() == w.radius();
  const double coef = Dim / disc.kernels().ref_density.n0;
  const auto& idx = list.indices();
  const std::size_t n = ps.size();
  number_density.resize(n);
  divergence.resize(n);
  density_kernel_density.resize(same ? 0 : n);
  parallel_for(n, [&](std::size_t i) {
    double sum_w = 0.0, sum_wk = 0.0, div = 0.0;
    if (ps.kind[i] != ParticleKind::Dummy) {
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        const Vec<Dim> r = ps.position[j] - ps.position[i];
        const double d = r.norm();
        const double wk = w.value(d);
        sum_w += same ? wk : ws.value(d);
        if (wk <= 0.0) continue;
        sum_wk += wk;
        div += (ps.velocity[j] - ps.velocity[i]).dot(r) * wk / (d * d);
      }
    }
    number_density[i] = sum_w;
    if (!same) density_kernel_density[i] = sum_wk;
    divergence[i] = coef * div;
  });
}

template struct StartState<2>;
template struct StartState<3>;

}  // namespace smps
