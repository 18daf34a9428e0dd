#pragma once
// The kernels a run uses (number density, Laplacian, pressure gradient, and
// the number density of the PPE source's density term), each with its
// reference sums on the initial lattice, built once from the scene's numerics.
#include "smps/operators/kernel.hpp"
#include "smps/operators/lattice_reference.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

struct KernelSet {
  Kernel density, laplacian, gradient, source_density;
  LatticeReference ref_density, ref_laplacian, ref_gradient, ref_source_density;
  double laplacian_coef = 0.0;  // 2d / (lambda n0) of the Laplacian kernel

  KernelSet() = default;
  KernelSet(const NumericsConfig& numerics, double l0, int dim);
  // The widest support of them (m).
  double max_radius() const;
};

}  // namespace smps
