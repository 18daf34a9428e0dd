#pragma once
// Kernels (weight functions) w(r) with their first and second derivatives in
// r. Values are inline: they sit in every hot loop.
//
//  Rational          w = re/r - 1 (r < re), the standard MPS weight; it is
//                    not normalised (MPS divides by the lattice's n0).
//  SphQuintic        Morris (1997) quintic, support 3h, unit integral.
//  ModifiedQuintic   the SMPS kernel (paper eq. 1): inner piece 2q^5-60q+84,
//                    so w'' = 40 q^3 >= 0 on [0,1): repulsion grows
//                    monotonically as particles approach. Unit integral.
#include <cmath>
#include <limits>

#include "smps/setup/numerics.hpp"

namespace smps {

// Normalisation constant C_d (integral of C_d/h^d * shape = 1) of the
// quintic kernels in dimension d = 1, 2, 3.
double quintic_normalisation(KernelType type, int dim);

class Kernel {
 public:
  Kernel() = default;
  // radius: support radius in metres (re for Rational, 3h for quintics).
  Kernel(KernelType type, double radius, int dim);

  KernelType type() const { return type_; }
  double radius() const { return radius_; }
  // A squared distance above this is outside the support whatever the
  // rounding of its square root (radius^2 with 4 ulps to spare): a pair
  // beyond it has w = 0 without the root being taken.
  double outside_squared() const { return outside_squared_; }
  double h() const { return h_; }

  double value(double r) const {
    if (r >= radius_) return 0.0;
    switch (type_) {
      case KernelType::Rational:
        return radius_ / r - 1.0;
      case KernelType::SphQuintic: {
        const double q = r * inv_h_;
        const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
        double s = pow5(a);
        if (q < 2.0) s -= 6.0 * pow5(b);
        if (q < 1.0) s += 15.0 * pow5(c);
        return sigma_ * s;
      }
      case KernelType::ModifiedQuintic: {
        const double q = r * inv_h_;
        if (q < 1.0) return sigma_ * (2.0 * pow5(q) - 60.0 * q + 84.0);
        double s = pow5(3.0 - q);
        if (q < 2.0) s -= 6.0 * pow5(2.0 - q);
        return sigma_ * s;
      }
    }
    return 0.0;
  }

  // dw/dr
  double first(double r) const {
    if (r >= radius_) return 0.0;
    switch (type_) {
      case KernelType::Rational:
        return -radius_ / (r * r);
      case KernelType::SphQuintic: {
        const double q = r * inv_h_;
        double s = -5.0 * pow4(3.0 - q);
        if (q < 2.0) s += 30.0 * pow4(2.0 - q);
        if (q < 1.0) s -= 75.0 * pow4(1.0 - q);
        return sigma_ * inv_h_ * s;
      }
      case KernelType::ModifiedQuintic: {
        const double q = r * inv_h_;
        if (q < 1.0) return sigma_ * inv_h_ * (10.0 * pow4(q) - 60.0);
        double s = -5.0 * pow4(3.0 - q);
        if (q < 2.0) s += 30.0 * pow4(2.0 - q);
        return sigma_ * inv_h_ * s;
      }
    }
    return 0.0;
  }

  // d2w/dr2
  double second(double r) const {
    if (r >= radius_) return 0.0;
    switch (type_) {
      case KernelType::Rational:
        return 2.0 * radius_ / (r * r * r);
      case KernelType::SphQuintic: {
        const double q = r * inv_h_;
        double s = 20.0 * pow3(3.0 - q);
        if (q < 2.0) s -= 120.0 * pow3(2.0 - q);
        if (q < 1.0) s += 300.0 * pow3(1.0 - q);
        return sigma_ * inv_h_ * inv_h_ * s;
      }
      case KernelType::ModifiedQuintic: {
        const double q = r * inv_h_;
        if (q < 1.0) return sigma_ * inv_h_ * inv_h_ * 40.0 * pow3(q);
        double s = 20.0 * pow3(3.0 - q);
        if (q < 2.0) s -= 120.0 * pow3(2.0 - q);
        return sigma_ * inv_h_ * inv_h_ * s;
      }
    }
    return 0.0;
  }

  // w(0), finite for the quintics (used as the self term of a volume sum).
  double self_value() const { return type_ == KernelType::Rational ? 0.0 : value(0.0); }

 private:
  static double pow3(double x) { return x * x * x; }
  static double pow4(double x) { const double y = x * x; return y * y; }
  static double pow5(double x) { const double y = x * x; return y * y * x; }

  KernelType type_ = KernelType::Rational;
  double radius_ = 1.0;
  double h_ = 1.0;
  double inv_h_ = 1.0;
  double sigma_ = 1.0;  // C_d / h^d for the quintics
  double outside_squared_ = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();
};

}  // namespace smps
