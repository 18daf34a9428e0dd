#pragma once
// The PPE's boundary terms: neighbours whose pressure is known rather than
// solved for, moved to the right-hand side of the rows that see them.
//   A free-surface neighbour j held at q_j:   b_i += a_ij q_j.
//   A dummy neighbour j under DUMMY_HYDROSTATIC, p_j = p_i + G . r_ij with
//   G = rho (g - a_wall):                      b_i += a_ij G . r_ij
// (the pair term a_ij (p_i - p_j) = -a_ij G . r_ij is known). The matrix is
// unchanged: symmetric, with the Dirichlet neighbours on its diagonal.
#include <cstdint>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

template <int Dim>
struct KnownNeighbors {
  PairGeometry<Dim> pairs;
  const Kernel& laplacian;  // w_lap
  const std::vector<ParticleKind>& kind;
  const std::vector<std::uint8_t>& surface;
  const std::vector<double>* surface_value = nullptr;  // q; null = all 0
  const Vec<Dim>* dummy_gradient = nullptr;             // G; null = dummies left out
  double coef = 0.0;                                    // a_ij = coef w_lap(r_ij)
};

// Adds the terms to b (one value per particle) for every particle that is
// an unknown of the PPE (not a dummy, not on the surface).
template <int Dim>
void add_known_neighbor_terms(const KnownNeighbors<Dim>& known, std::vector<double>& b);

}  // namespace smps
