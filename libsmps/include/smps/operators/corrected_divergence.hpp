#pragma once
// The first-order corrected MPS divergence: the standard model's pair sum
// with the correction matrix of Khayyer and Gotoh (2011, J. Comput. Phys.
// 230, 3093-3118) and Duan, Koshizuka, Yamaji, Chen, Li and Tamai (2018,
// Int. J. Numer. Methods Eng. 115, 1287-1314: a corrective matrix in every
// operator):
//   <div u>_i = trace( C_i^-1 sum_j (u_j - u_i) r_ij^T w_ij / |r_ij|^2 ),
//   C_i       = sum_j r_ij r_ij^T w_ij / |r_ij|^2,
// over every neighbour (fluid, wall and dummy), with w the density kernel.
// It is exact for any linear velocity field wherever C_i is invertible,
// whatever the particle distribution, and equals the standard
// (d/n0) sum (u_j - u_i) . r_ij w_ij / |r_ij|^2 on the initial lattice
// (C_i = (n0/d) I there). The standard model is not: on a lattice strained
// by F = I + dt A (a linear flow after one step), it returns about 2.3 tr(A)
// for a traceless A's second-order divergence, which the projection turns
// into a pressure 2.3 times too large (Monaghan's elliptical drop).
// Where det(C_i)/(trace(C_i)/d)^d falls below `min_det_ratio` (one-sided or
// sparse neighbourhoods: spray), the particle takes the standard model.
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// For non-dummy particles; dummies get 0. n0: the lattice reference density
// of `kernel` (for the fallback).
template <int Dim>
void divergence_corrected(const PairGeometry<Dim>& pairs, const Kernel& kernel,
                          const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double n0,
                          double min_det_ratio, std::vector<double>& div);

}  // namespace smps
