#pragma once
// The pressure gradient, a strategy the scene selects (numerics.gradient):
// standard MPS (mps_gradient.hpp) or the SMPS symmetric form
// (symmetric_gradient.hpp). Built once from the numerics by
// make_pressure_gradient; the correction stage calls evaluate() every step.
#include <cstdint>
#include <memory>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/operators/kernel_set.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

// What every gradient reads.
template <int Dim>
struct GradientInput {
  PairGeometry<Dim> pairs;
  const std::vector<ParticleKind>& kind;
  const std::vector<double>& pressure;
  const std::vector<std::uint8_t>& compute;  // 1 where the gradient is wanted
  // Null: dummy particles carry no pressure and are left out (the standard
  // MPS wall). Else the hydrostatic pressure gradient rho (g - a_wall) that
  // gives a dummy j seen from i the pressure p_i + G . r_ij
  // (numerics.dummy_pressure = DUMMY_HYDROSTATIC).
  const Vec<Dim>* dummy_gradient = nullptr;
  // p_min over i and its solved neighbours only, leaving out the
  // extrapolated ones (numerics.wall_pressure = WALL_SOLVED_WET).
  bool minimum_over_solved = false;
  // Free-surface flags, read by PressureReference::MinimumInterior.
  const std::vector<std::uint8_t>* free_surface = nullptr;
};

// The pressure particle j (at r = x_j - x_i) carries as seen from i, or
// false when j carries none (a dummy whose pressure is not extrapolated).
template <int Dim>
inline bool neighbor_pressure(const GradientInput<Dim>& in, std::size_t i, std::uint32_t j, const Vec<Dim>& r,
                              double& p) {
  if (in.kind[j] != ParticleKind::Dummy) {
    p = in.pressure[j];
    return true;
  }
  if (!in.dummy_gradient) return false;
  p = in.pressure[i] + in.dummy_gradient->dot(r);
  return true;
}

// What the gradient at i subtracts from p_j: p_i itself, or the minimum over
// i and its pressure-carrying neighbours in `row` (i's pairs within the
// support of the gradient's kernel, PairGeometry::gather). MinimumInterior
// takes p_i on the free surface: there the neighbours lie on one side, so
// the shift p_i - p_min adds a net force (p_i - p_min) sum r_ij w_ij / n_j
// that points out of the fluid. With p >= 0 it vanishes (p_i = 0 = p_min on
// the surface); with tension kept (p < 0 inside) it flings the surface out.
template <int Dim>
double reference_pressure(const GradientInput<Dim>& in, const std::vector<Pair<Dim>>& row, std::size_t i,
                          PressureReference reference) {
  double pm = in.pressure[i];
  if (reference == PressureReference::Own) return pm;
  if (reference == PressureReference::MinimumInterior && in.free_surface && (*in.free_surface)[i]) return pm;
  for (const Pair<Dim>& p : row) {
    double pj;
    if (in.minimum_over_solved && in.kind[p.j] == ParticleKind::Dummy) continue;
    if (neighbor_pressure(in, i, p.j, p.r, pj)) pm = std::min(pm, pj);
  }
  return pm;
}

template <int Dim>
class PressureGradient {
 public:
  virtual ~PressureGradient() = default;
  // Sets grad[i] (resized to the particle count) for every particle with
  // compute[i] != 0. Returns how many particles fell back to a simpler form.
  virtual std::size_t evaluate(const GradientInput<Dim>& in, std::vector<Vec<Dim>>& grad) = 0;
  virtual const char* name() const = 0;
};

template <int Dim>
std::unique_ptr<PressureGradient<Dim>> make_pressure_gradient(const NumericsConfig& numerics,
                                                              const KernelSet& kernels);

}  // namespace smps
