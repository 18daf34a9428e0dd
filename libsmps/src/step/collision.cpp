#include "smps/step/collision.hpp"

#include <Eigen/LU>

#include "smps/common/parallel.hpp"
#include "smps/operators/corrected_divergence.hpp"

namespace smps {

namespace {

// Below this det(M)/(trace(M)/d)^d the neighbourhood is too one-sided for a
// gradient (the symmetric gradient's default fallback ratio).
constexpr double kMinDetRatio = 0.2;

}  // namespace

template <int Dim>
void Collision<Dim>::velocity_gradients(const ParticleSet<Dim>& ps, const PairGeometry<Dim>& pairs,
                                        const Kernel& kernel, double rc) {
  const auto& list = pairs.list();
  const auto& idx = list.indices();
  gradient_.resize(ps.size());
  parallel_for(ps.size(), [&](std::size_t i) {
    gradient_[i].setZero();
    if (ps.kind[i] != ParticleKind::Fluid) return;
    bool close = false;
    for (std::uint32_t k = list.begin(i); k < list.end(i) && !close; ++k) {
      const std::uint32_t j = idx[k];
      const double d2 = (ps.position[j] - ps.position[i]).squaredNorm();
      close = ps.kind[j] != ParticleKind::Dummy && d2 > 0.0 && d2 < rc * rc;
    }
    if (!close) return;
    Mat<Dim> moment, du_dr;
    corrected_gradient_sums(pairs, kernel, i, ps.velocity,
                            [&](std::uint32_t j) { return ps.kind[j] != ParticleKind::Dummy; }, moment, du_dr);
    if (regular_moment(moment, kMinDetRatio)) gradient_[i] = du_dr * moment.inverse();
  });
}

template <int Dim>
void Collision<Dim>::apply(ParticleSet<Dim>& ps, const PairGeometry<Dim>& pairs, const Kernel& gradient_kernel,
                           double rc, double e, double dt) {
  const auto& list = pairs.list();
  const auto& idx = list.indices();
  const std::size_t n = ps.size();
  const bool non_affine = velocity_ == CollisionVelocity::NonAffine;
  if (non_affine) velocity_gradients(ps, pairs, gradient_kernel, rc);
  du_.resize(n);
  parallel_for(n, [&](std::size_t i) {
    if (ps.kind[i] != ParticleKind::Fluid) return;
    Vec<Dim> du = Vec<Dim>::Zero();
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      const std::uint32_t j = idx[k];
      const Vec<Dim> r = ps.position[j] - ps.position[i];
      const double d = r.norm();
      if (d >= rc || d <= 0.0) continue;
      const Vec<Dim> nrm = r / d;
      const bool fluid_pair = ps.kind[j] == ParticleKind::Fluid;
      Vec<Dim> relative = ps.velocity[i] - ps.velocity[j];
      // Against a wall the whole approach counts: the wall does not strain.
      if (non_affine && fluid_pair) relative += 0.5 * (gradient_[i] + gradient_[j]) * r;
      const double approach = relative.dot(nrm);
      if (approach <= 0.0) continue;
      const double share = fluid_pair ? 0.5 : 1.0;  // equal mass, or a rigid wall
      du -= (share * (1.0 + e) * approach) * nrm;
    }
    du_[i] = du;
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.kind[i] != ParticleKind::Fluid) continue;
    ps.velocity[i] += du_[i];
    ps.position[i] += dt * du_[i];
  }
}

template class Collision<2>;
template class Collision<3>;

}  // namespace smps
