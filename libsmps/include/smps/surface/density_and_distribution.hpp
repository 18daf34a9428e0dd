#pragma once
// The density test plus two tests of the neighbour distribution (after
// Tanaka and Masunaga 2010 and Khayyer et al. 2009): a fluid particle is also
// on the surface when it has fewer than ratio N0 neighbours within the
// density radius, or when the weighted centroid of those neighbours lies
// more than an offset from it (a one-sided neighbourhood). Walls are judged
// by density alone: their neighbourhood is one-sided by construction.
#include "smps/surface/density_threshold.hpp"

namespace smps {

struct DistributionCriteria {
  double neighbor_ratio = 0.85;  // N_i < ratio N0
  int n0_neighbors = 1;          // N0 on the perfect lattice (density kernel)
  double centroid_offset = 0.2;  // m: |sum r_ij w / sum w| above this is one-sided
};

template <int Dim>
class DensityAndDistributionSurface final : public SurfaceDetector<Dim> {
 public:
  DensityAndDistributionSurface(DensityThresholdSurface<Dim> density, DistributionCriteria criteria)
      : density_(density), c_(criteria) {}

  std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) override;
  const char* name() const override { return "DENSITY_AND_DISTRIBUTION"; }

 private:
  DensityThresholdSurface<Dim> density_;
  DistributionCriteria c_;
};

extern template class DensityAndDistributionSurface<2>;
extern template class DensityAndDistributionSurface<3>;

}  // namespace smps
