#pragma once
// The geometry of the pairs of a neighbour list at one particle
// configuration, evaluated where an operator reads it instead of stored.
// Storing a pair's offset, distance and three kernel values for every listed
// pair (about 50 a particle in 2D, 270 in 3D, 48 B each) was most of the
// memory of a large run; each operator now takes them from the positions.
// The values are the ones a stored cache held, bit for bit: the same
// expressions on the same positions. A pair beyond a kernel's support is
// dismissed on its squared distance, without a square root.
#include <cmath>
#include <cstdint>
#include <vector>

#include "smps/neighbors/neighbor_list.hpp"
#include "smps/operators/kernel.hpp"

namespace smps {

// Entry k of the list's row i: the pair i -> j = indices[k].
template <int Dim>
struct Pair {
  std::uint32_t j = 0;
  Vec<Dim> r;     // x_j - x_i
  double d = 0;   // |x_j - x_i|
  double w = 0;   // the kernel's weight w(d), where weighted() or gather() filled it
};

template <int Dim>
class PairGeometry {
 public:
  PairGeometry(const NeighborList<Dim>& list, const std::vector<Vec<Dim>>& x) : list_(&list), x_(&x) {}

  const NeighborList<Dim>& list() const { return *list_; }

  Pair<Dim> at(std::size_t i, std::uint32_t k) const {
    Pair<Dim> p;
    p.j = list_->indices()[k];
    p.r = (*x_)[p.j] - (*x_)[i];
    p.d = p.r.norm();
    return p;
  }
  // Fills p and returns true unless the pair is certainly outside the
  // kernel's support (w = 0 there); a pair that passes may still have w = 0.
  bool within(const Kernel& kernel, std::size_t i, std::uint32_t k, Pair<Dim>& p) const {
    p.j = list_->indices()[k];
    p.r = (*x_)[p.j] - (*x_)[i];
    const double d2 = p.r.squaredNorm();
    if (d2 > kernel.outside_squared()) return false;
    p.d = std::sqrt(d2);  // = p.r.norm()
    return true;
  }
  // Fills p, its weight included, and returns true where the kernel's weight
  // is positive.
  bool weighted(const Kernel& kernel, std::size_t i, std::uint32_t k, Pair<Dim>& p) const {
    if (!within(kernel, i, k, p)) return false;
    p.w = kernel.value(p.d);
    return p.w > 0.0;
  }
  // row <- the pairs of row i with w > 0, in list order: for an operator
  // that passes over the row more than once (`row` is the caller's, reused).
  void gather(const Kernel& kernel, std::size_t i, std::vector<Pair<Dim>>& row) const {
    row.clear();
    Pair<Dim> p;
    for (std::uint32_t k = list_->begin(i); k < list_->end(i); ++k)
      if (weighted(kernel, i, k, p)) row.push_back(p);
  }
  // w(|r_ij|), 0 outside the support.
  double weight(const Kernel& kernel, std::size_t i, std::uint32_t k) const {
    Pair<Dim> p;
    return weighted(kernel, i, k, p) ? p.w : 0.0;
  }

 private:
  const NeighborList<Dim>* list_;
  const std::vector<Vec<Dim>>* x_;
};

}  // namespace smps
