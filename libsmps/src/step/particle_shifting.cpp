#include "smps/step/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

#include "smps/common/parallel.hpp"

namespace smps {

namespace {
constexpr double kAntiClumping = 0.2;  // R of Lind et al. (2012), exponent 4
}

template <int Dim>
ParticleShifting<Dim>::ParticleShifting(const NumericsConfig& num, double l0)
    : enabled_(num.shifting == Shifting::Fickian || num.shifting == Shifting::FickianMeanFrame),
      mean_frame_(num.shifting == Shifting::FickianMeanFrame),
      velocity_correction_(num.shifting_velocity_correction),
      l0_(l0),
      coefficient_(num.shifting_coefficient),
      max_shift_(num.shifting_max * l0),
      kernel_(KernelType::SphQuintic, 3.0 * l0, Dim),
      w_l0_(kernel_.value(l0)),
      volume_(std::pow(l0, Dim)) {}

template <int Dim>
Vec<Dim> ParticleShifting<Dim>::velocity_change(const ParticleSet<Dim>& ps, const NeighborList<Dim>& list,
                                                std::size_t i, const Vec<Dim>& dr) const {
  using Mat = Eigen::Matrix<double, Dim, Dim>;
  const auto& idx = list.indices();
  const double support2 = kernel_.radius() * kernel_.radius();
  Mat moment = Mat::Zero(), flux = Mat::Zero();  // sum w r r^T, sum w (u_j - u_i) r^T
  for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
    const std::uint32_t j = idx[k];
    if (ps.kind[j] != ParticleKind::Fluid) continue;
    const Vec<Dim> r = ps.position[j] - ps.position[i];
    const double d2 = r.squaredNorm();
    if (d2 >= support2 || d2 <= 0.0) continue;
    const double w = kernel_.value(std::sqrt(d2));
    moment += w * r * r.transpose();
    flux += w * (ps.velocity[j] - ps.velocity[i]) * r.transpose();
  }
  // Well posed when the smallest eigenvalue is not negligible against the
  // mean one: det >= 1e-3 (tr / Dim)^Dim. A half-plane neighbourhood (a flat
  // surface) halves both eigenvalues and passes; a single line of spray has
  // one eigenvalue zero and gets no correction.
  const double mean = moment.trace() / Dim;
  if (!(mean > 0.0) || moment.determinant() < 1e-3 * std::pow(mean, Dim)) return Vec<Dim>::Zero();
  return flux * moment.inverse() * dr;
}

template <int Dim>
double ParticleShifting<Dim>::apply(ParticleSet<Dim>& ps, const Discretisation<Dim>& disc, double dt) {
  const auto& list = disc.list();
  const auto& idx = list.indices();
  const std::size_t n = ps.size();
  shift_.assign(n, Vec<Dim>::Zero());
  if (velocity_correction_) dvel_.assign(n, Vec<Dim>::Zero());
  // Near the surface: a surface particle, or one with a surface neighbour
  // within the shifting kernel's support.
  near_surface_.assign(n, 0);
  const double support = kernel_.radius();
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    if (ps.free_surface[i]) {
      near_surface_[i] = 1;
      continue;
    }
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      if (ps.free_surface[j] && ps.kind[j] == ParticleKind::Fluid &&
          (ps.position[j] - ps.position[i]).squaredNorm() < support * support) {
        near_surface_[i] = 1;
        break;
      }
    }
  }
  Vec<Dim> frame = Vec<Dim>::Zero();
  if (mean_frame_) {
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == ParticleKind::Fluid) {
        frame += ps.velocity[i];
        ++fluid;
      }
    if (fluid) frame /= static_cast<double>(fluid);
  }
  double largest = 0.0;
  parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static) reduction(max : largest)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != ParticleKind::Fluid) continue;
      Vec<Dim> grad_c = Vec<Dim>::Zero();
      for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
        const std::uint32_t j = idx[k];
        const Vec<Dim> r = ps.position[j] - ps.position[i];  // r_ij
        const double d = r.norm();
        if (d >= support || d <= 0.0) continue;
        const double ratio = kernel_.value(d) / w_l0_;
        const double r2 = ratio * ratio;
        // grad_i W(|x_i - x_j|) = W'(d) (x_i - x_j) / d = -W'(d) r_ij / d
        grad_c -= (volume_ * (1.0 + kAntiClumping * r2 * r2) * kernel_.first(d) / d) * r;
      }
      const double diffusion = coefficient_ * l0_ * (ps.velocity[i] - frame).norm() * dt;
      Vec<Dim> dr = -diffusion * grad_c;
      if (near_surface_[i]) {
        const double g = grad_c.norm();
        if (g > 0.0) {
          const Vec<Dim> normal = grad_c / g;
          dr -= dr.dot(normal) * normal;
        }
      }
      const double len = dr.norm();
      if (len > max_shift_) dr *= max_shift_ / len;
      shift_[i] = dr;
      if (velocity_correction_) dvel_[i] = velocity_change(ps, list, i, dr);
      largest = std::max(largest, std::min(len, max_shift_));
    }
  });
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind[i] == ParticleKind::Fluid) {
      ps.position[i] += shift_[i];
      if (velocity_correction_) ps.velocity[i] += dvel_[i];
    }
  return largest;
}

template class ParticleShifting<2>;
template class ParticleShifting<3>;

}  // namespace smps
