#pragma once
// Free-surface detection by the neighbour distribution alone: a fluid
// particle is on the surface when the density-weighted centroid of its
// neighbours within the density radius lies more than an offset from it
// (|sum_j w_ij r_ij| / sum_j w_ij > surface_centroid_offset l0: a one-sided
// neighbourhood), or when it has none. This is the centroid test of
// DENSITY_AND_DISTRIBUTION (density_and_distribution.hpp) without its two
// tests that change under a pure strain: neither the number density nor the
// neighbour count enters. A neighbourhood strained by a linear flow (rows
// closer than l0 in one direction, farther in the other) changes n* by
// several per cent and moves neighbours in and out of the density radius,
// but keeps its centroid on the particle, so no interior particle is set to
// p = 0 (with the count test at 0.85 N0, Monaghan's elliptical drop has
// interior particles flagged from t = 1 ms and a centre pressure ten times
// the exact one); a compressed top row stays one-sided, so it is still
// flagged. Walls are judged by density (n* < beta n0), as in
// DENSITY_AND_DISTRIBUTION: their neighbourhood is one-sided by construction.
// But a wall below beta n0 is on the surface only where the water ends: no
// fluid within its density radius, or a fluid neighbour on the surface. A
// floor particle whose fluid has risen 0.1 l0 falls below beta n0 under the
// whole depth of the tank, and p = 0 there swings the tank's pressure by
// half, down one step and up the next.
// A dry wall (above the water) is left out of the fluid's centroid: it is
// where the fluid ends, not more fluid. Counted, the walls above a 3D tank's
// top corner pull its centroid to 0.21 l0 (0.38 l0 mid-surface), and the
// corner leaves the surface as soon as it moves. A wall is dry below
// kDryWallRatio n0: on the still tank's lattice the wall particles level with
// the top row have n* = 0.93 n0 (0.99 where two walls meet, in 3D) and keep
// their place in the centroid, which leaves the second row's centroid on the
// particle; the ones a row above the water have 0.75 n0 (2D) and 0.79 n0
// (3D).
#include "smps/surface/density_and_distribution.hpp"

namespace smps {

template <int Dim>
class DistributionSurface final : public SurfaceDetector<Dim> {
 public:
  static constexpr double kDryWallRatio = 0.85;

  // n0: of the density kernel on the lattice.
  DistributionSurface(DensityThresholdSurface<Dim> wall_density, double n0, DistributionCriteria criteria)
      : wall_density_(wall_density), dry_wall_(kDryWallRatio, n0), c_(criteria) {}

  std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) override;
  const char* name() const override { return "DISTRIBUTION"; }

 private:
  DensityThresholdSurface<Dim> wall_density_;
  DensityThresholdSurface<Dim> dry_wall_;
  DistributionCriteria c_;
};

extern template class DistributionSurface<2>;
extern template class DistributionSurface<3>;

}  // namespace smps
