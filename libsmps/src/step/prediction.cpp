#include "smps/step/prediction.hpp"

#include "smps/common/parallel.hpp"
#include "smps/operators/laplacian.hpp"
#include "smps/operators/mirrored_wall_velocity.hpp"

namespace smps {

template <int Dim>
void Prediction<Dim>::apply(ParticleSet<Dim>& ps, Discretisation<Dim>& disc, const WallGroups<Dim>& walls,
                            const Vec<Dim>& gravity, double nu, WallVelocity wall_velocity,
                            ViscousLaplacian laplacian, int reorder_interval, double dt, StepReport& rep) {
  if (nu > 0.0) {
    if (disc.refresh(ps, reorder_interval)) rep.neighbor_rebuild = true;
    disc.use_positions(ps.position);
    const std::vector<Vec<Dim>>* u = &ps.velocity;
    if (wall_velocity == WallVelocity::NoSlipMirrored) {
      mirrored_wall_velocity(disc.pairs(), disc.kernels().laplacian, ps.kind, ps.velocity, viscous_u_);
      u = &viscous_u_;
    }
    if (laplacian == ViscousLaplacian::Local)
      laplacian_fluid_local(disc.pairs(), disc.kernels().laplacian, ps.kind, *u, disc.kernels().laplacian_coef,
                            lap_u_);
    else
      laplacian_fluid(disc.pairs(), disc.kernels().laplacian, ps.kind, *u, disc.kernels().laplacian_coef, lap_u_);
  }
  const std::size_t n = ps.size();
  parallel_for(n, [&](std::size_t i) {
    if (ps.kind[i] == ParticleKind::Fluid) {
      Vec<Dim> a = gravity;
      if (nu > 0.0) a += nu * lap_u_[i];
      ps.velocity[i] += dt * a;
    } else if (ps.wall_group[i] >= 0) {
      ps.velocity[i] = walls.velocity(ps.wall_group[i]);
    }
    ps.position[i] += dt * ps.velocity[i];
  });
}

template class Prediction<2>;
template class Prediction<3>;

}  // namespace smps
