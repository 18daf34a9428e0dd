#pragma once
// SURFACE_HYDROSTATIC: the Dirichlet value of a free-surface fluid particle
// that puts p = 0 on the interface rather than at its centre, from the body
// force alone:
//   p_s = rho (l0 / 2) max(0, -g . n_s),
// with n_s the outward normal (against the density-weighted centroid of the
// particle's fluid and wall neighbours) and l0/2 the distance from a
// surface particle's centre to the interface of a flat surface. At rest
// this is the exact hydrostatic pressure of the top row, rho g l0 / 2,
// which removes the uniform error of rho g l0 / 2 (1.25 % of rho g H at
// H/40) that p = 0 at the top row's centres leaves in a tank. Unlike
// SURFACE_EXTRAPOLATED it reads no pressure, so it feeds no pressure noise
// back into the next step's boundary values; it leaves out the particles'
// own acceleration (zero at rest), and without gravity it is p = 0. This is
// the free-surface offset the standard MPS condition neglects (Koshizuka
// and Oka 1996 impose p = 0 at the surface particles' centres); the ghost
// treatment of the same offset is the "space potential particle" of
// Tsukamoto, Chen, Cheng, Chen and Koshizuka (2016, Comput. Part. Mech. 3,
// 1-17). Walls flagged as surface keep p = 0.
#include "smps/surface/surface_dirichlet.hpp"

namespace smps {

template <int Dim>
class HydrostaticSurfacePressure final : public SurfaceDirichlet<Dim> {
 public:
  explicit HydrostaticSurfacePressure(double l0) : offset_(0.5 * l0) {}
  bool all_zero() const override { return false; }
  void values(const SurfaceDirichletInput<Dim>& in, std::vector<double>& value) override;

 private:
  double offset_;  // distance from a surface particle to the interface (m)
};

extern template class HydrostaticSurfacePressure<2>;
extern template class HydrostaticSurfacePressure<3>;

}  // namespace smps
