#pragma once
// What one step did: the numbers a progress line, a diagnostics row or a
// co-simulation reply needs.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace smps {

// A fluid particle taken out of the run because it left the domain.
struct RemovedParticle {
  std::uint32_t id = 0;
  std::array<double, 3> position{};  // where it was (m); z = 0 in 2D
};

struct StepReport {
  long step = 0;            // steps completed after this one
  double time = 0.0;        // simulated time after the step (s)
  double dt = 0.0;          // the step taken (s)
  int ppe_iterations = 0;   // 1 for a direct solve
  double ppe_residual = 0;  // |A p - b| / |b|
  std::size_t ppe_unknowns = 0;
  std::size_t surface_particles = 0;
  std::size_t gradient_fallbacks = 0;  // particles where L_i was near singular
  double max_speed = 0.0;   // after the step (m/s)
  bool neighbor_rebuild = false;
  std::vector<RemovedParticle> removed;  // this step (empty almost always)
  bool ppe_setup = false;      // the solver rebuilt its analysis or hierarchy this step
  double seconds_ppe = 0.0;    // wall time in PPE assembly + solve
  double seconds_total = 0.0;  // wall time of the whole step
  // Where the step's wall time went (they add up to seconds_total): the
  // neighbour search (list rebuilds and reorders), the PPE's source and
  // matrix, its solve, and everything else (number density, surface,
  // viscosity, gradient, correction, wall forces).
  double seconds_neighbors = 0.0;
  double seconds_ppe_assembly = 0.0;
  double seconds_ppe_solve = 0.0;
  double seconds_operators = 0.0;
};

}  // namespace smps
