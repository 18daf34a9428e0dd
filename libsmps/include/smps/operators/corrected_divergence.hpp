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
#include <cmath>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// The two sums of the corrected gradient of u at particle i, over the
// neighbours j that counted(j) accepts:
//   C_i = sum_j r_ij r_ij^T w_ij / |r_ij|^2,  B_i = sum_j (u_j - u_i) r_ij^T w_ij / |r_ij|^2,
// so that B_i C_i^-1 is grad u (u_j - u_i = G r_ij) for a linear field.
template <int Dim, class Counted>
void corrected_gradient_sums(const PairGeometry<Dim>& pairs, const Kernel& kernel, std::size_t i,
                             const std::vector<Vec<Dim>>& u, Counted counted, Mat<Dim>& C, Mat<Dim>& B) {
  const auto& list = pairs.list();
  C.setZero();
  B.setZero();
  for (std::uint32_t k = list.begin(i); k < list.end(i); ++k) {
    Pair<Dim> p;
    if (!pairs.weighted(kernel, i, k, p) || !counted(p.j)) continue;
    const Vec<Dim> a = (p.w / (p.d * p.d)) * p.r;
    C.noalias() += a * p.r.transpose();
    B.noalias() += (u[p.j] - u[i]) * a.transpose();
  }
}

// Whether C_i is far enough from singular to invert: det(C)/(trace(C)/d)^d
// at least min_det_ratio.
template <int Dim>
bool regular_moment(const Mat<Dim>& C, double min_det_ratio) {
  const double mean = C.trace() / Dim;
  return mean > 0.0 && C.determinant() >= min_det_ratio * std::pow(mean, Dim);
}

// For non-dummy particles; dummies get 0. n0: the lattice reference density
// of `kernel` (for the fallback).
template <int Dim>
void divergence_corrected(const PairGeometry<Dim>& pairs, const Kernel& kernel,
                          const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double n0,
                          double min_det_ratio, std::vector<double>& div);

}  // namespace smps
