#include "smps/step/wall_pressure.hpp"

#include "smps/common/parallel.hpp"

namespace smps {

template <int Dim>
WallPressureModel<Dim>::WallPressureModel(const NumericsConfig& num, double rho, const Vec<Dim>& g)
    : mode_(num.wall_pressure), gradient_(rho * g) {}

template <int Dim>
const std::vector<ParticleKind>& WallPressureModel<Dim>::pressure_kinds(const ParticleSet<Dim>& ps) {
  if (mode_ == WallPressure::SolvedWet) {
    // The surface flags are the last step's: the contact line moves by a
    // fraction of l0 per step.
    kinds_ = ps.kind;
    for (std::size_t i = 0; i < kinds_.size(); ++i)
      if (kinds_[i] == ParticleKind::Wall && i < ps.free_surface.size() && ps.free_surface[i])
        kinds_[i] = ParticleKind::Dummy;
    return kinds_;
  }
  if (mode_ != WallPressure::Hydrostatic) return ps.kind;
  kinds_ = ps.kind;
  for (auto& k : kinds_)
    if (k == ParticleKind::Wall) k = ParticleKind::Dummy;
  return kinds_;
}

template <int Dim>
void WallPressureModel<Dim>::fill_wall_pressure(ParticleSet<Dim>& ps, const Discretisation<Dim>& disc) const {
  if (mode_ != WallPressure::Hydrostatic) return;
  const auto& list = disc.list();
  const PairGeometry<Dim> pairs = disc.pairs();
  const Kernel& laplacian = disc.kernels().laplacian;
  const std::size_t n = ps.size();
  parallel_for(n, [&](std::size_t i) {
    if (ps.kind[i] != ParticleKind::Wall) return;
    double sum_w = 0.0, sum_p = 0.0;
    for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
      Pair<Dim> p;
      if (!pairs.weighted(laplacian, i, k, p) || ps.kind[p.j] != ParticleKind::Fluid) continue;
      // p_w = p_f + G . (x_w - x_f), and x_w - x_f = -r_ij here (i the wall).
      sum_p += p.w * (ps.pressure[p.j] - gradient_.dot(p.r));
      sum_w += p.w;
    }
    ps.pressure[i] = sum_w > 0.0 ? std::max(0.0, sum_p / sum_w) : 0.0;
  });
}

template class WallPressureModel<2>;
template class WallPressureModel<3>;

}  // namespace smps
