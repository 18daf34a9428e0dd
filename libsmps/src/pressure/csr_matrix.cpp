#include "smps/pressure/csr_matrix.hpp"

#include <algorithm>
#include <cmath>

#include "smps/common/parallel.hpp"

namespace smps {

void CsrMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.resize(rows);
  parallel_for(rows, [&](int i) {
    double s = 0.0;
    for (int k = row_ptr[i]; k < row_ptr[i + 1]; ++k) s += val[k] * x[col[k]];
    y[i] = s;
  });
}

bool CsrMatrix::is_symmetric(double tolerance) const {
  for (int i = 0; i < rows; ++i)
    for (int k = row_ptr[i]; k < row_ptr[i + 1]; ++k) {
      const int j = col[k];
      // rows are sorted: binary search for (j, i)
      const auto first = col.begin() + row_ptr[j], last = col.begin() + row_ptr[j + 1];
      const auto it = std::lower_bound(first, last, i);
      if (it == last || *it != i) return false;
      const double other = val[static_cast<std::size_t>(it - col.begin())];
      if (std::abs(other - val[k]) > tolerance * std::max(std::abs(val[k]), 1e-300)) return false;
    }
  return true;
}

}  // namespace smps
