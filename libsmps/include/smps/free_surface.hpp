#pragma once
// Free-surface detection: which particles get the Dirichlet condition p = 0.
#include <cstdint>
#include <vector>

#include "smps/operators.hpp"

namespace smps {

struct SurfaceCriteria {
  SurfaceRule rule = SurfaceRule::DensityThreshold;
  double beta = 0.97;             // n* < beta n0
  double n0 = 1.0;                // reference number density (density kernel)
  double neighbor_ratio = 0.85;   // N_i < ratio N0
  int n0_neighbors = 1;           // N0 on the perfect lattice
  double density_radius = 1.0;    // m, radius within which N_i is counted
  double centroid_offset = 0.2;   // m: |sum r_ij w / sum w| above this is one-sided
};

// Flags fluid and wall particles on the free surface (flag[i] = 1). Dummies
// are never flagged. Returns the number flagged.
template <int Dim>
std::size_t detect_free_surface(const NeighborList<Dim>& list, const PairCache<Dim>& cache,
                                const std::vector<ParticleKind>& kind, const std::vector<double>& n,
                                const SurfaceCriteria& criteria, std::vector<std::uint8_t>& flag);

// A connected group of pressure unknowns with no free-surface neighbour has
// no pressure level (its PPE block is singular). Small ones are spray (two or
// three particles so close that the rational kernel makes their n* exceed
// beta n0): flag them as free surface. Larger ones are left alone, so that a
// sealed tank is reported rather than silently zeroed. `w` holds the
// Laplacian kernel values (the PPE's connectivity). Returns the number of
// particles flagged.
template <int Dim>
std::size_t release_isolated_groups(const NeighborList<Dim>& list, const std::vector<double>& w,
                                    const std::vector<ParticleKind>& kind, std::size_t max_group_size,
                                    std::vector<std::uint8_t>& flag, std::vector<int>& scratch);

}  // namespace smps
