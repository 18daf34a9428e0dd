#pragma once
// Free-surface detection, a strategy the scene selects
// (numerics.surface_rule): which particles get the Dirichlet condition p = 0.
// Built once from the numerics by make_surface_detector.
#include <cstdint>
#include <memory>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/operators/kernel_set.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

// What every detector reads, at the predicted positions.
template <int Dim>
struct SurfaceInput {
  PairGeometry<Dim> pairs;
  const Kernel& density;  // the density kernel
  const std::vector<ParticleKind>& kind;
  const std::vector<double>& number_density;  // with the density kernel
};

// Particle i's neighbours within the density kernel's radius: the count
// test of the spray guard and of the squeezed fragments.
template <int Dim>
int neighbors_within_density_radius(const SurfaceInput<Dim>& in, std::size_t i) {
  int count = 0;
  Pair<Dim> p;
  for (std::uint32_t k = in.pairs.list().begin(i); k < in.pairs.list().end(i); ++k)
    count += in.pairs.within(in.density, i, k, p) && p.d < in.density.radius();
  return count;
}

template <int Dim>
class SurfaceDetector {
 public:
  virtual ~SurfaceDetector() = default;
  // Sets flag[i] = 1 (resized to the particle count) for fluid and wall
  // particles on the free surface; dummies are never flagged. Returns the
  // number flagged.
  virtual std::size_t detect(const SurfaceInput<Dim>& in, std::vector<std::uint8_t>& flag) = 0;
  virtual const char* name() const = 0;
};

template <int Dim>
std::unique_ptr<SurfaceDetector<Dim>> make_surface_detector(const NumericsConfig& numerics, const KernelSet& kernels,
                                                            double l0);

}  // namespace smps
