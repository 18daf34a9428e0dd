#include "smps/operators.hpp"

#include "smps/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace smps {

namespace {
inline bool carries_pressure(ParticleKind k) { return k != ParticleKind::Dummy; }

// p_i_min: min of p over i and its pressure-carrying neighbours within w's support.
template <int Dim>
double reference_pressure(const NeighborList<Dim>& list, const std::vector<double>& w,
                          const std::vector<ParticleKind>& kind, const std::vector<double>& p, std::size_t i,
                          GradientReference ref) {
  double pm = p[i];
  if (ref == GradientReference::OwnPressure) return pm;
  const auto& idx = list.indices();
  for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
    const std::uint32_t j = idx[k];
    if (w[k] > 0.0 && carries_pressure(kind[j])) pm = std::min(pm, p[j]);
  }
  return pm;
}

template <int Dim>
void resize_terms(GradientTerms<Dim>& t, std::size_t n) {
  t.multiplier.resize(n);
  t.p_ref.resize(n);
  t.mps_form.assign(n, 0);
}

template <int Dim>
void record_terms(GradientTerms<Dim>& t, std::size_t i, const Mat<Dim>& m, double p_ref, bool mps_form) {
  t.multiplier[i] = m;
  t.p_ref[i] = p_ref;
  t.mps_form[i] = mps_form ? 1 : 0;
}
}  // namespace

template <int Dim>
void PairCache<Dim>::update(const NeighborList<Dim>& list, const std::vector<Vec<Dim>>& x, const Kernel* density,
                            const Kernel* laplacian, const Kernel* gradient) {
  const std::size_t m = list.pairs();
  rij.resize(m);
  dist.resize(m);
  if (density) w_density.resize(m);
  if (laplacian) w_laplacian.resize(m);
  if (gradient) w_gradient.resize(m);
  const auto& idx = list.indices();
  const std::size_t n = list.size();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(n) >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const Vec<Dim> r = x[idx[k]] - x[i];
      const double d = r.norm();
      rij[k] = r;
      dist[k] = d;
      if (density) w_density[k] = density->value(d);
      if (laplacian) w_laplacian[k] = laplacian->value(d);
      if (gradient) w_gradient[k] = gradient->value(d);
    }
  }
}

template <int Dim>
void number_density(const NeighborList<Dim>& list, const std::vector<double>& w, std::vector<double>& n) {
  const std::size_t np = list.size();
  n.resize(np);
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    double s = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) s += w[k];
    n[i] = s;
  }
}

template <int Dim>
void neighbor_count(const NeighborList<Dim>& list, const std::vector<double>& dist, double radius,
                    std::vector<int>& count) {
  const std::size_t np = list.size();
  count.resize(np);
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    int c = 0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) c += dist[k] < radius;
    count[i] = c;
  }
}

template <int Dim>
void volume_density(const NeighborList<Dim>& list, const std::vector<double>& w, double self_value,
                    std::vector<double>& n) {
  number_density(list, w, n);
  for (auto& v : n) v += self_value;
}

template <int Dim>
void gradient_mps(const NeighborList<Dim>& list, const PairCache<Dim>& cache, const std::vector<double>& w,
                  const std::vector<ParticleKind>& kind, const std::vector<double>& p, double n0,
                  GradientReference ref, const std::vector<std::uint8_t>& compute, std::vector<Vec<Dim>>& grad,
                  GradientTerms<Dim>* terms) {
  const std::size_t np = list.size();
  grad.resize(np);
  if (terms) resize_terms(*terms, np);
  const auto& idx = list.indices();
  const double coef = Dim / n0;
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (!compute[i]) continue;
    const double pm = reference_pressure(list, w, kind, p, i, ref);
    Vec<Dim> g = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      if (w[k] <= 0.0 || !carries_pressure(kind[j])) continue;
      const double d = cache.dist[k];
      g += ((p[j] - pm) * w[k] / (d * d)) * cache.rij[k];
    }
    grad[i] = coef * g;
    if (terms) record_terms(*terms, i, Mat<Dim>(coef * Mat<Dim>::Identity()), pm, true);
  }
}

template <int Dim>
std::size_t gradient_symmetric(const NeighborList<Dim>& list, const PairCache<Dim>& cache,
                               const std::vector<double>& w, const std::vector<double>& fallback_w,
                               const std::vector<ParticleKind>& kind, const std::vector<double>& p,
                               const std::vector<double>& volume_n, const SymmetricGradientOptions& options,
                               const std::vector<std::uint8_t>& compute, std::vector<Vec<Dim>>& grad,
                               GradientTerms<Dim>* terms) {
  const std::size_t np = list.size();
  grad.resize(np);
  if (terms) resize_terms(*terms, np);
  const auto& idx = list.indices();
  std::size_t fallbacks = 0;
#pragma omp parallel for schedule(static) reduction(+ : fallbacks) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (!compute[i]) continue;
    const double pm = reference_pressure(list, w, kind, p, i, options.reference);
    Mat<Dim> L = Mat<Dim>::Zero();
    Vec<Dim> s = Vec<Dim>::Zero();
    int used = 0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      if (w[k] <= 0.0 || !carries_pressure(kind[j])) continue;
      const double a = w[k] / volume_n[j];
      const Vec<Dim>& r = cache.rij[k];
      L.noalias() += (a * r) * r.transpose();
      s += (a * (p[j] - pm)) * r;
      ++used;
    }
    // Guard: L is near singular where the neighbourhood is one-sided or
    // sparse (free surface, splashes). The determinant ratio is scale-free:
    // 1 for an isotropic neighbourhood, 0 for a degenerate one.
    const double tr = L.trace();
    const double mean = tr / Dim;
    const double ratio = (used > Dim && mean > 0.0) ? L.determinant() / std::pow(mean, Dim) : 0.0;
    if (ratio >= options.min_det_ratio) {
      const Mat<Dim> m = L.inverse();
      grad[i] = m * s;
      if (terms) record_terms(*terms, i, m, pm, false);
      continue;
    }
    ++fallbacks;
    if (options.fallback == GradientFallback::Scalar) {
      const Mat<Dim> m = (tr > 0.0 ? Dim / tr : 0.0) * Mat<Dim>::Identity();
      grad[i] = m * s;
      if (terms) record_terms(*terms, i, m, pm, false);
    } else {
      const double pmf = reference_pressure(list, fallback_w, kind, p, i, options.reference);
      Vec<Dim> g = Vec<Dim>::Zero();
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        if (fallback_w[k] <= 0.0 || !carries_pressure(kind[j])) continue;
        const double d = cache.dist[k];
        g += ((p[j] - pmf) * fallback_w[k] / (d * d)) * cache.rij[k];
      }
      grad[i] = (Dim / options.fallback_n0) * g;
      if (terms) record_terms(*terms, i, Mat<Dim>((Dim / options.fallback_n0) * Mat<Dim>::Identity()), pmf, true);
    }
  }
  return fallbacks;
}

template <int Dim>
void laplacian_fluid(const NeighborList<Dim>& list, const std::vector<double>& w,
                     const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double coef,
                     std::vector<Vec<Dim>>& out) {
  const std::size_t np = list.size();
  out.resize(np);
  const auto& idx = list.indices();
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (kind[i] != ParticleKind::Fluid) continue;
    Vec<Dim> s = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) s += w[k] * (u[idx[k]] - u[i]);
    out[i] = coef * s;
  }
}

template <int Dim>
void divergence_mps(const NeighborList<Dim>& list, const PairCache<Dim>& cache, const std::vector<double>& w,
                    const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double n0,
                    std::vector<double>& div) {
  const std::size_t np = list.size();
  div.resize(np);
  const auto& idx = list.indices();
  const double coef = Dim / n0;
#pragma omp parallel for schedule(static) if(static_cast<std::size_t>(np) >= kParallelMinItems)
  for (std::size_t i = 0; i < np; ++i) {
    if (kind[i] == ParticleKind::Dummy) continue;
    double s = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      if (w[k] <= 0.0) continue;
      const double d = cache.dist[k];
      s += (u[idx[k]] - u[i]).dot(cache.rij[k]) * w[k] / (d * d);
    }
    div[i] = coef * s;
  }
}

#define SMPS_INSTANTIATE_OPERATORS(D)                                                                          \
  template struct PairCache<D>;                                                                                \
  template void number_density<D>(const NeighborList<D>&, const std::vector<double>&, std::vector<double>&);   \
  template void neighbor_count<D>(const NeighborList<D>&, const std::vector<double>&, double,                  \
                                  std::vector<int>&);                                                          \
  template void volume_density<D>(const NeighborList<D>&, const std::vector<double>&, double,                  \
                                  std::vector<double>&);                                                       \
  template void gradient_mps<D>(const NeighborList<D>&, const PairCache<D>&, const std::vector<double>&,       \
                                const std::vector<ParticleKind>&, const std::vector<double>&, double,          \
                                GradientReference, const std::vector<std::uint8_t>&, std::vector<Vec<D>>&,     \
                                GradientTerms<D>*);                                                            \
  template std::size_t gradient_symmetric<D>(                                                                  \
      const NeighborList<D>&, const PairCache<D>&, const std::vector<double>&, const std::vector<double>&,     \
      const std::vector<ParticleKind>&, const std::vector<double>&, const std::vector<double>&,                \
      const SymmetricGradientOptions&, const std::vector<std::uint8_t>&, std::vector<Vec<D>>&,                 \
      GradientTerms<D>*);                                                                                      \
  template void laplacian_fluid<D>(const NeighborList<D>&, const std::vector<double>&,                         \
                                   const std::vector<ParticleKind>&, const std::vector<Vec<D>>&, double,       \
                                   std::vector<Vec<D>>&);                                                      \
  template void divergence_mps<D>(const NeighborList<D>&, const PairCache<D>&, const std::vector<double>&,     \
                                  const std::vector<ParticleKind>&, const std::vector<Vec<D>>&, double,        \
                                  std::vector<double>&);

SMPS_INSTANTIATE_OPERATORS(2)
SMPS_INSTANTIATE_OPERATORS(3)

}  // namespace smps
