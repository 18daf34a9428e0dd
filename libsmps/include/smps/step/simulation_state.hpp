#pragma once
// SimulationState<Dim>: what the next steps of a Simulation depend on that
// cannot be derived from its setup. Simulation::state() exports it between
// steps, and Simulation(setup, state) continues from it: given the setup in
// force when it was exported and the same number of OpenMP threads, the
// continued simulation takes bit for bit the steps the exporting one would
// have taken (io/checkpoint.hpp writes it to a file).
//
// Besides the particles and the clock this holds what a fresh Simulation
// would otherwise derive differently: the domain (derived from the initial
// particles when the scene has none), the removal counts, each wall group's
// current velocity (set by a co-simulation), and the neighbour list's
// history, so that the continued run rebuilds and reorders at the same
// steps. The list itself, reference densities and the
// stages' work arrays are rebuilt from these.
#include <cstddef>
#include <vector>

#include "smps/particles/particle_set.hpp"

namespace smps {

template <int Dim>
struct NeighborListState {
  // The positions the list was last built at, in the particles' current
  // order (a reorder and a removal both rebuild it at once).
  std::vector<Vec<Dim>> built_at;
  long builds = 0;                  // lists built so far
  long rebuilds_since_reorder = 0;  // builds since the particles were last sorted by cell
};

template <int Dim>
struct SimulationState {
  ParticleSet<Dim> particles;
  double time = 0.0;  // s
  long steps = 0;
  std::size_t initial_fluid = 0;  // fluid particles the run started with
  std::size_t removed = 0;        // fluid particles taken out since (left the domain)
  Vec<Dim> domain_min = Vec<Dim>::Zero(), domain_max = Vec<Dim>::Zero();
  std::vector<Vec<Dim>> wall_velocity;  // per wall group, indexed like particles.group_names
  NeighborListState<Dim> list;
};

}  // namespace smps
