#include "smps/operators/symmetric_gradient.hpp"

#include <cmath>

#include "smps/common/parallel.hpp"
#include "smps/operators/number_density.hpp"

namespace smps {

template <int Dim>
SymmetricGradient<Dim>::SymmetricGradient(const Kernel& kernel, SymmetricGradientOptions options,
                                          MpsGradient<Dim> fallback)
    : kernel_(kernel), options_(options), fallback_(std::move(fallback)) {}

template <int Dim>
std::size_t SymmetricGradient<Dim>::evaluate(const GradientInput<Dim>& in, std::vector<Vec<Dim>>& grad) {
  volume_density(in.pairs, kernel_, options_.self_value, volume_n_);
  const std::size_t np = in.pairs.list().size();
  grad.resize(np);
  std::size_t fallbacks = 0;
  parallel_region(threads_for(np), [&] {
    std::vector<Pair<Dim>> row;
#pragma omp for schedule(static) reduction(+ : fallbacks)
    for (std::size_t i = 0; i < np; ++i) {
      if (!in.compute[i]) continue;
      in.pairs.gather(kernel_, i, row);
      const double pm = reference_pressure(in, row, i, options_.reference);
      Mat<Dim> L = Mat<Dim>::Zero();
      Vec<Dim> s = Vec<Dim>::Zero();
      int used = 0;
      for (const Pair<Dim>& p : row) {
        double pj;
        if (!neighbor_pressure(in, i, p.j, p.r, pj)) continue;
        // A dummy has no neighbour row, hence no volume density of its own:
        // it sits on the initial lattice, so it takes the lattice's.
        const double a =
            p.w / (in.kind[p.j] == ParticleKind::Dummy ? options_.lattice_volume_density : volume_n_[p.j]);
        L.noalias() += (a * p.r) * p.r.transpose();
        s += (a * (pj - pm)) * p.r;
        ++used;
      }
      // The determinant ratio is scale-free: 1 for an isotropic
      // neighbourhood, 0 for a degenerate one.
      const double tr = L.trace();
      const double mean = tr / Dim;
      const double ratio = (used > Dim && mean > 0.0) ? L.determinant() / std::pow(mean, Dim) : 0.0;
      if (ratio >= options_.min_det_ratio) {
        grad[i] = L.inverse() * s;
        continue;
      }
      ++fallbacks;
      if (options_.fallback == GradientFallback::Scalar)
        grad[i] = ((tr > 0.0 ? Dim / tr : 0.0) * Mat<Dim>::Identity()) * s;
      else
        grad[i] = fallback_.at(in, i, row);
    }
  });
  return fallbacks;
}

template class SymmetricGradient<2>;
template class SymmetricGradient<3>;

}  // namespace smps
