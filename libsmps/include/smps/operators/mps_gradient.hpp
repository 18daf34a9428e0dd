#pragma once
// Standard MPS pressure gradient (Koshizuka and Oka 1996):
//   <grad p>_i = (d / n0) sum_j (p_j - p_ref) r_ij w_ij / |r_ij|^2
// over fluid and wall neighbours.
#include "smps/operators/pressure_gradient.hpp"

namespace smps {

template <int Dim>
class MpsGradient final : public PressureGradient<Dim> {
 public:
  // kernel: the weight w_ij; n0: its lattice reference density.
  MpsGradient(const Kernel& kernel, double n0, PressureReference reference);

  std::size_t evaluate(const GradientInput<Dim>& in, std::vector<Vec<Dim>>& grad) override;
  const char* name() const override { return "GRADIENT_MPS"; }
  // The gradient at one particle (also the symmetric gradient's fallback);
  // `row` is work space, reused.
  Vec<Dim> at(const GradientInput<Dim>& in, std::size_t i, std::vector<Pair<Dim>>& row) const;

 private:
  Kernel kernel_;
  double coef_;  // d / n0
  PressureReference reference_;
};

extern template class MpsGradient<2>;
extern template class MpsGradient<3>;

}  // namespace smps
