#pragma once
// Pressure unknowns that no free-surface particle anchors.
#include <cstdint>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"

namespace smps {

// A connected group of pressure unknowns with no free-surface neighbour has
// no pressure level: its PPE block is singular. Groups of at most
// max_group_size particles are spray (a few particles so close that the
// rational kernel makes their n* exceed beta n0, flying free): they are
// flagged as free surface. Larger groups are left alone, so that a sealed
// tank is reported by the solver rather than silently zeroed. `laplacian` is
// the Laplacian kernel (its support is the PPE's connectivity); `scratch` is reused
// between calls. Returns the number of particles flagged. The groups are
// found by a union-find that runs on the OpenMP threads; the result does not
// depend on their number.
// Work arrays of the union-find, one entry a particle, kept between steps.
struct GroupScratch {
  std::vector<std::uint32_t> parent;          // a link towards the group's root (its smallest index)
  std::vector<std::uint32_t> count;           // at a root: the group's size, bit 31 if anchored
  std::vector<std::uint8_t> touches_flagged;  // the particle has a flagged neighbour
};

template <int Dim>
std::size_t release_isolated_groups(const PairGeometry<Dim>& pairs, const Kernel& laplacian,
                                    const std::vector<ParticleKind>& kind, std::size_t max_group_size,
                                    std::vector<std::uint8_t>& flag, GroupScratch& scratch);

}  // namespace smps
