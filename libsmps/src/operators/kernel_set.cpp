#include "smps/operators/kernel_set.hpp"

#include <algorithm>

namespace smps {

KernelSet::KernelSet(const NumericsConfig& num, double l0, int dim)
    : density(num.density_kernel.type, num.density_kernel.radius * l0, dim),
      laplacian(num.laplacian_kernel.type, num.laplacian_kernel.radius * l0, dim),
      gradient(num.gradient_kernel.type, num.gradient_kernel.radius * l0, dim),
      source_density(num.source_density_kernel.value_or(num.density_kernel).type,
                     num.source_density_kernel.value_or(num.density_kernel).radius * l0, dim),
      ref_density(lattice_reference(density, l0, dim)),
      ref_laplacian(lattice_reference(laplacian, l0, dim)),
      ref_gradient(lattice_reference(gradient, l0, dim)),
      ref_source_density(lattice_reference(source_density, l0, dim)),
      laplacian_coef(2.0 * dim / (ref_laplacian.lambda * ref_laplacian.n0)) {}

double KernelSet::max_radius() const { return std::max({density.radius(), laplacian.radius(), gradient.radius(), source_density.radius()}); }

}  // namespace smps
