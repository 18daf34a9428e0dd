#pragma once
// Fixed-size vector and matrix types for a Dim-dimensional particle code.
#include <Eigen/Dense>

namespace smps {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

}  // namespace smps
