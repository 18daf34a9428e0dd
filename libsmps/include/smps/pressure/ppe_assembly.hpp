#pragma once
// Assembly of the pressure Poisson equation, the symmetric positive definite
// system A p = b over the particles that carry an unknown pressure (fluid and
// wall particles off the free surface).
//
// Row i:  sum_j a_ij (p_i - p_j) + shift p_i = b_i,  a_ij = coef * w_lap(r_ij),
// where j runs over fluid and wall neighbours; a free-surface j has p_j = 0
// (Dirichlet), so it adds to the diagonal only. A is symmetric because
// w_lap(r_ij) = w_lap(r_ji), and positive definite when each connected body
// touches at least one surface particle or shift > 0.
//
// The layout says which unknowns the system carries; the solver asks for
// one (PressureSolver::layout). Every layout has the same pressures: the
// extra unknowns of the wider layouts are surface particles, each alone in
// its row and column (d p_i = 0), so they decouple and come out 0.
#include <cstdint>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/pressure/csr_matrix.hpp"

namespace smps {

enum class PpeLayout {
  // Unknowns: fluid and wall particles off the surface; an entry wherever
  // w_lap > 0. The smallest system; its unknowns change with the surface.
  Reduced,
  // Unknowns: every fluid and wall particle, so that unknown k stays the
  // same particle from step to step (until the particles are reordered or
  // their number changes); entries wherever w_lap > 0 between particles off
  // the surface.
  AllParticles,
  // AllParticles with an entry for every pair of the neighbour list, skin
  // included (explicit zeros where w_lap = 0 or a particle is on the
  // surface): the pattern lasts as long as the list.
  ListPattern,
};

struct PpeSystem {
  CsrMatrix matrix;
  Eigen::VectorXd rhs;
  Eigen::VectorXd solution;
  std::vector<int> unknown_of;             // particle -> unknown index, or -1
  std::vector<std::uint32_t> particle_of;  // unknown -> particle
  std::vector<int> row_fill;               // entries written per row (assembly work space)
  // What the stamps of `matrix` were made from.
  PpeLayout layout = PpeLayout::Reduced;
  long list_build = -1, particle_order = -1;
  std::uint64_t stamps = 0;
};

// Assembles A and b (b from `source`, one value per particle) and sets the
// initial guess from `pressure` (warm start). Rows come out sorted, because
// the neighbour rows are sorted and unknowns follow particle order.
// `particle_order` changes whenever the particles were permuted (it keeps
// the numbering stamp of the wider layouts honest).
template <int Dim>
void assemble_ppe(const PairGeometry<Dim>& pairs, const Kernel& laplacian, const std::vector<ParticleKind>& kind,
                  const std::vector<std::uint8_t>& surface,
                  const std::vector<double>& source, const std::vector<double>& pressure, double coef,
                  double diagonal_shift, PpeSystem& system, PpeLayout layout = PpeLayout::Reduced,
                  long particle_order = 0);

}  // namespace smps
