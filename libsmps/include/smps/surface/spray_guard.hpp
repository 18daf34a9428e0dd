#pragma once
// A guard on top of any free-surface rule: a fluid particle with fewer than
// ratio N0 neighbours within the density radius is on the surface whatever
// its number density. Two spray particles squeezed together in one step get
// a large n* from the rational kernel's singularity at r = 0 and pass the
// density test as interior; their PPE rows, anchored only by a distant
// surface neighbour, then give a pressure of millions of pascals that flings
// them out at hundreds of metres per second. The count test is that of
// Tanaka and Masunaga (2010; density_and_distribution.hpp), here at a ratio
// low enough (half the lattice's count) that no interior particle,
// compressed or strained, is flagged by it: only sparse clusters are.
#include <memory>

#include "smps/surface/surface_detector.hpp"

namespace smps {

template <int Dim>
class SprayGuardSurface final : public SurfaceDetector<Dim> {
 public:
  // rule: the scene's surface rule; the guard flags fluid particles with
  // fewer than ratio * n0_neighbors neighbours within the density kernel's
  // radius.
  SprayGuardSurface(std::unique_ptr<SurfaceDetector<Dim>> rule, double ratio, int n0_neighbors)
      : rule_(std::move(rule)), count_limit_(ratio * n0_neighbors) {}

  std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) override;
  const char* name() const override { return rule_->name(); }

 private:
  std::unique_ptr<SurfaceDetector<Dim>> rule_;
  double count_limit_;
};

extern template class SprayGuardSurface<2>;
extern template class SprayGuardSurface<3>;

}  // namespace smps
