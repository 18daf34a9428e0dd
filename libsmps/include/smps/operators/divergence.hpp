#pragma once
// The MPS divergence of a velocity field (the mixed PPE source reads it).
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// (d/n0) sum_j (u_j - u_i) . r_ij w_ij / |r_ij|^2 for non-dummy particles.
template <int Dim>
void divergence_mps(const PairGeometry<Dim>& pairs, const Kernel& kernel, const std::vector<ParticleKind>& kind,
                    const std::vector<Vec<Dim>>& u, double n0,
                    std::vector<double>& div);

}  // namespace smps
