#pragma once
// The fluid particles whose kernel support the free surface cuts.
#include <cstdint>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// cut[i] = 1 for a fluid particle on the free surface or with a free-surface
// fluid particle within `kernel`'s support, else 0 (resized to the particle
// count). Under a flat surface that is the rows within the support's radius:
// a sum over the support misses the particles above the surface there.
template <int Dim>
void mark_surface_cut_support(const PairGeometry<Dim>& pairs, const Kernel& kernel,
                              const std::vector<ParticleKind>& kind, const std::vector<std::uint8_t>& free_surface,
                              std::vector<std::uint8_t>& cut);

}  // namespace smps
