#pragma once
// The MPS Laplacian of Koshizuka and Oka (1996), applied to the velocity for
// viscosity, and a locally normalised form of it for free surfaces.
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// coef * sum_j (u_j - u_i) w_ij with coef = 2d / (lambda n0), over all
// neighbours (walls and dummies carry their prescribed velocity: no slip),
// for fluid particles only.
template <int Dim>
void laplacian_fluid(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                     const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out);

// numerics.viscous_laplacian = VISCOUS_LAPLACIAN_LOCAL: the same pair sum
// normalised by the particle's own second moment instead of the lattice's,
//   2d sum_j (u_j - u_i) w_ij / sum_j |r_ij|^2 w_ij,
// equal to the standard form on the lattice (sum |r|^2 w = lambda n0 there).
// Where neighbours are missing (a free surface, a thin sheet) the standard
// form divides a truncated sum by the full lattice's moment (the
// inconsistency of the MPS Laplacian at boundaries shown by Souto-Iglesias,
// Macia, Gonzalez and Cercos-Pita 2013, Comput. Phys. Commun. 184, 732-745):
// at a flat free surface it gives half of u_yy for a field with u_y = 0
// there, this 0.83 of it (the rational kernel, re = 3.1 l0). Its weights
// stay positive, so an explicit viscous step still only relaxes u_i towards
// its neighbours. The moment is not taken below half the lattice's (a flat
// surface has 0.6 of it): at a sheet's tip or in spray, where it is smaller
// still, the form is at most twice as stiff as the standard one inside the
// fluid instead of growing like 1/|r|^2 for a lone pair. Under the viscous
// time-step limit (dt <= 0.125 l0^2 / nu) nu dt times its diagonal is then
// at most 0.41 in 2D (0.20 for the standard form; lambda = 2.45 l0^2),
// below the 1 at which an explicit step would overshoot. coef: the
// standard form's 2d / (lambda n0).
template <int Dim>
void laplacian_fluid_local(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                           const std::vector<Vec<Dim>>& u, double coef, std::vector<Vec<Dim>>& out);

}  // namespace smps
