#include "smps/operators/mps_gradient.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
MpsGradient<Dim>::MpsGradient(const Kernel& kernel, double n0, PressureReference reference)
    : kernel_(kernel), coef_(Dim / n0), reference_(reference) {}

template <int Dim>
Vec<Dim> MpsGradient<Dim>::at(const GradientInput<Dim>& in, std::size_t i,
                              std::vector<Pair<Dim>>& row) const {
  in.pairs.gather(kernel_, i, row);
  const double pm = reference_pressure(in, row, i, reference_);
  Vec<Dim> g = Vec<Dim>::Zero();
  for (const Pair<Dim>& p : row) {
    double pj;
    if (!neighbor_pressure(in, i, p.j, p.r, pj)) continue;
    g += ((pj - pm) * p.w / (p.d * p.d)) * p.r;
  }
  return coef_ * g;
}

template <int Dim>
std::size_t MpsGradient<Dim>::evaluate(const GradientInput<Dim>& in, std::vector<Vec<Dim>>& grad) {
  const std::size_t np = in.pairs.list().size();
  grad.resize(np);
  parallel_region(threads_for(np), [&] {
    std::vector<Pair<Dim>> row;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if (in.compute[i]) grad[i] = at(in, i, row);
  });
  return 0;
}

template class MpsGradient<2>;
template class MpsGradient<3>;

}  // namespace smps
