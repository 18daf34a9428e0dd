#pragma once
// The MPS Laplacian of Koshizuka and Oka (1996), applied to the velocity for
// viscosity.
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// coef * sum_j (u_j - u_i) w_ij with coef = 2d / (lambda n0), over all
// neighbours (walls and dummies carry their prescribed velocity: no slip),
// for fluid particles only.
template <int Dim>
void laplacian_fluid(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                     const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out);

}  // namespace smps
