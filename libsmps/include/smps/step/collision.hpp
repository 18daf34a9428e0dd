#pragma once
// The standard MPS collision model (an option, numerics.collision): pairs
// closer than alpha l0 and approaching exchange their normal momentum with
// restitution e. Under COLLISION_NON_AFFINE the approach is measured against
// the local linear flow: u_i - u_j + G (x_j - x_i), with G the pair's mean
// velocity gradient, each corrected on its own neighbourhood (exact for a
// linear field). A smooth strain that brings rows closer than alpha l0 is
// then left alone; a pair that closes in faster than the flow around it is
// still stopped.
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

template <int Dim>
class Collision {
 public:
  void configure(CollisionVelocity velocity) { velocity_ = velocity; }
  // distance: alpha l0 (m). Gathered per particle from the pre-collision
  // velocities, so the loop is race-free. gradient_kernel: the support and
  // weight of the velocity gradient (the density kernel), used under
  // CollisionVelocity::NonAffine.
  void apply(ParticleSet<Dim>& particles, const PairGeometry<Dim>& pairs, const Kernel& gradient_kernel,
             double distance, double restitution, double dt);

 private:
  // G of the fluid particles with a pair closer than the collision distance
  // (zero elsewhere, and where the neighbourhood's moment matrix is near
  // singular: the relative velocity decides there).
  void velocity_gradients(const ParticleSet<Dim>& ps, const PairGeometry<Dim>& pairs, const Kernel& kernel,
                          double distance);

  CollisionVelocity velocity_ = CollisionVelocity::Relative;
  std::vector<Vec<Dim>> du_;  // work arrays, reused
  std::vector<Mat<Dim>> gradient_;
};

extern template class Collision<2>;
extern template class Collision<3>;

}  // namespace smps
