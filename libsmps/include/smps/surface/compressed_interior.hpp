#pragma once
// On top of every other rule (the spray guard included): a fluid particle
// whose number density exceeds the lattice's n0 is interior. The Dirichlet
// condition p = 0 stands for the fluid's boundary with the air, where a
// particle misses neighbours and n < n0; a particle with more than a full
// neighbourhood is not there, whatever the shape of its neighbourhood says.
// A rule by the neighbourhood's shape alone (DISTRIBUTION) flags every
// particle of a sheet one or two particles thick, and there two particles
// closing on each other at p = 0 meet nothing in the pressure equation that
// parts them: the sheet ejected by the drop at 16 m/s, without the collision
// model, brings such a pair within 0.02 l0. Kept in the equation, the pair's
// own compression gives it the pressure that parts it (numerics
// .surface_compressed_interior; Koshizuka and Oka's own test, n < beta n0,
// flags no such particle).
#include <memory>

#include "smps/surface/surface_detector.hpp"

namespace smps {

template <int Dim>
class CompressedInteriorSurface final : public SurfaceDetector<Dim> {
 public:
  // rule: the surface rule (with its guard); n0: the density kernel's
  // lattice number density.
  CompressedInteriorSurface(std::unique_ptr<SurfaceDetector<Dim>> rule, double n0)
      : rule_(std::move(rule)), n0_(n0) {}

  std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) override;
  const char* name() const override { return rule_->name(); }

 private:
  std::unique_ptr<SurfaceDetector<Dim>> rule_;
  double n0_;
};

extern template class CompressedInteriorSurface<2>;
extern template class CompressedInteriorSurface<3>;

}  // namespace smps
