#pragma once
// What every stage of the step shares: the three kernels with their lattice
// references, the Verlet neighbour list over the particles, and the pairs'
// geometry at the positions of the stage.
#include "smps/neighbors/neighbor_list.hpp"
#include "smps/neighbors/pair_geometry.hpp"
#include "smps/operators/kernel_set.hpp"
#include "smps/particles/particle_set.hpp"
#include "smps/setup/numerics.hpp"
#include "smps/step/simulation_state.hpp"

namespace smps {

template <int Dim>
class Discretisation {
 public:
  Discretisation() = default;
  Discretisation(const NumericsConfig& numerics, double l0);

  const KernelSet& kernels() const { return kernels_; }
  const NeighborList<Dim>& list() const { return list_; }
  // The listed pairs at the positions last given to use_positions; those
  // positions must still be the ones the caller means.
  PairGeometry<Dim> pairs() const { return {list_, *positions_}; }

  // Rebuilds the list (list radius = widest kernel + skin) once a particle
  // has moved half the skin since the last build, or on the first call.
  // Every `reorder_interval` rebuilds (0 = never) the particles are first
  // sorted by cell for cache locality. Returns true when it rebuilt.
  bool refresh(ParticleSet<Dim>& particles, int reorder_interval);
  // The particle set changed size (particles removed): the next refresh
  // rebuilds the list.
  void invalidate() { force_rebuild_ = true; }
  // The positions that pairs() evaluates the pairs at, until the next call.
  void use_positions(const std::vector<Vec<Dim>>& x) { positions_ = &x; }

  // The list's history, for a checkpoint (SimulationState).
  NeighborListState<Dim> state() const;
  // Builds the list exactly as it was when `state` was exported (from the
  // positions it was built at, not the particles' current ones) and takes
  // over its counters, so that later refreshes rebuild and reorder at the
  // same steps. Throws std::invalid_argument when the sizes disagree.
  void restore(const NeighborListState<Dim>& state, const std::vector<ParticleKind>& kind);

 private:
  KernelSet kernels_;
  double skin_ = 0.0, list_radius_ = 0.0;
  long rebuilds_since_reorder_ = 0;
  bool force_rebuild_ = false;
  NeighborList<Dim> list_;
  const std::vector<Vec<Dim>>* positions_ = nullptr;
};

extern template class Discretisation<2>;
extern template class Discretisation<3>;

}  // namespace smps
