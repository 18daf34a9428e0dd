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

#include <Eigen/Core>

#include "smps/neighbors/neighbor_list.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

template <int Dim>
class Collision {
 public:
  // gradient_radius: the support of the velocity gradient (m), used under
  // CollisionVelocity::NonAffine.
  void configure(CollisionVelocity velocity, double gradient_radius) {
    velocity_ = velocity;
    gradient_radius_ = gradient_radius;
  }
  // distance: alpha l0 (m). Gathered per particle from the pre-collision
  // velocities, so the loop is race-free.
  void apply(ParticleSet<Dim>& particles, const NeighborList<Dim>& list, double distance, double restitution,
             double dt);

 private:
  using Mat = Eigen::Matrix<double, Dim, Dim>;
  // G of the fluid particles with a pair closer than the collision distance
  // (zero elsewhere, and where the neighbourhood's moment matrix is near
  // singular: the relative velocity decides there).
  void velocity_gradients(const ParticleSet<Dim>& ps, const NeighborList<Dim>& list, double distance);

  CollisionVelocity velocity_ = CollisionVelocity::Relative;
  double gradient_radius_ = 0.0;
  std::vector<Vec<Dim>> du_;  // work arrays, reused
  std::vector<Mat> gradient_;
};

extern template class Collision<2>;
extern template class Collision<3>;

}  // namespace smps
