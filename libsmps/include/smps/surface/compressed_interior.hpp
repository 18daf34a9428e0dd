#pragma once
// On top of every other rule (the spray guard included): a fluid fragment
// squeezed together is interior. A rule by the neighbourhood's shape
// (DISTRIBUTION) and the spray guard flag every particle of a sheet one or
// two particles thick, and there two particles closing on each other at
// p = 0 meet nothing in the pressure equation that parts them: the sheet
// that the drop at 16 m/s ejects along the plate, without the collision
// model, brings such a pair within 0.08 l0. A fluid particle with fewer
// than half the lattice's neighbours within the density radius (a fragment:
// no particle of the interior or of a resting surface has so few; the top
// row of a lattice has 8 of 12) whose number density still exceeds the
// lattice's n0 is squeezed, not at the fluid's edge with the air, where p = 0
// belongs: kept in the equation, its own compression parts the pair
// (numerics.surface_compressed_interior). A resting surface is left to its
// rule: kept in the equation whenever n* > n0, the top row of the tank at
// rest raises its pressure error over 20,000 steps from 0.93 % to 1.01 % of
// rho g H.
#include <memory>

#include "smps/surface/surface_detector.hpp"

namespace smps {

template <int Dim>
class CompressedInteriorSurface final : public SurfaceDetector<Dim> {
 public:
  // Fragments: fewer than this fraction of the lattice's neighbours.
  static constexpr double kFragmentNeighborRatio = 0.5;

  // rule: the surface rule (with its guard); n0, n0_neighbors: the density
  // kernel's lattice number density and neighbour count.
  CompressedInteriorSurface(std::unique_ptr<SurfaceDetector<Dim>> rule, double n0, int n0_neighbors)
      : rule_(std::move(rule)), n0_(n0), count_limit_(kFragmentNeighborRatio * n0_neighbors) {}

  std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) override;
  const char* name() const override { return rule_->name(); }

 private:
  std::unique_ptr<SurfaceDetector<Dim>> rule_;
  double n0_;
  double count_limit_;
};

extern template class CompressedInteriorSurface<2>;
extern template class CompressedInteriorSurface<3>;

}  // namespace smps
