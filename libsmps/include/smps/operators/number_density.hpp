#pragma once
// Number density n_i = sum_j w_ij (MPS), and the SMPS volume density that
// includes the self term.
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// n_i = sum_{j != i} w(|r_ij|) over all neighbours (dummies included), for
// every non-dummy particle; dummies get 0.
template <int Dim>
void number_density(const PairGeometry<Dim>& pairs, const Kernel& kernel, std::vector<double>& n);

// SMPS volume density n_j = w(0) + sum_k w_jk (self term included, so that
// 1/n_j, the volume of j, stays bounded where j has few neighbours).
template <int Dim>
void volume_density(const PairGeometry<Dim>& pairs, const Kernel& kernel, double self_value, std::vector<double>& n);

}  // namespace smps
