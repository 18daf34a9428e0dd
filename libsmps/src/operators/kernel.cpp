#include "smps/operators/kernel.hpp"

#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace smps {

double quintic_normalisation(KernelType type, int dim) {
  constexpr double pi = std::numbers::pi;
  if (type == KernelType::SphQuintic) {
    switch (dim) {
      case 1: return 1.0 / 120.0;
      case 2: return 7.0 / (478.0 * pi);
      case 3: return 1.0 / (120.0 * pi);
    }
  } else if (type == KernelType::ModifiedQuintic) {
    // Exact integration of the modified shape: 1D 1/128, 2D 7/(488 pi)
    // (the paper's value), 3D 7/(846 pi); tests/unit/kernel_test checks them.
    switch (dim) {
      case 1: return 1.0 / 128.0;
      case 2: return 7.0 / (488.0 * pi);
      case 3: return 7.0 / (846.0 * pi);
    }
  } else {
    return 1.0;  // the rational MPS weight is normalised by n0 instead
  }
  throw std::invalid_argument("kernel normalisation: dimension " + std::to_string(dim) +
                              " is not 1, 2 or 3");
}

Kernel::Kernel(KernelType type, double radius, int dim) : type_(type), radius_(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("kernel radius must be positive");
  outside_squared_ = radius * radius * (1.0 + 4.0 * std::numeric_limits<double>::epsilon());
  if (type == KernelType::Rational) {
    h_ = radius;
    inv_h_ = 1.0 / radius;
    sigma_ = 1.0;
  } else {
    h_ = radius / 3.0;  // quintic support is 3h
    inv_h_ = 1.0 / h_;
    sigma_ = quintic_normalisation(type, dim) / std::pow(h_, dim);
  }
}

}  // namespace smps
