#pragma once
// The right-hand side of the PPE, a strategy the scene selects
// (numerics.ppe_source): the number-density deviation (Koshizuka and Oka
// 1996, number_density_source.hpp) or the mixed divergence + density source
// (Tanaka and Masunaga 2010, mixed_divergence_source.hpp). Built once by
// make_ppe_source.
#include <memory>
#include <vector>

#include "smps/neighbors/pair_geometry.hpp"
#include "smps/operators/kernel_set.hpp"
#include "smps/setup/numerics.hpp"

namespace smps {

// What every source reads, at the predicted positions and velocities.
template <int Dim>
struct SourceInput {
  PairGeometry<Dim> pairs;
  const std::vector<ParticleKind>& kind;
  const std::vector<Vec<Dim>>& velocity;      // u*
  const std::vector<double>& number_density;  // n* with the density kernel
  double density = 0.0;                       // rho (kg/m^3)
  double dt = 0.0;                            // s
  // At the start of the step (n^k, div u^k); only filled for a source whose
  // needs_start_state() is true.
  const std::vector<double>* start_density = nullptr;
  const std::vector<double>* start_divergence = nullptr;
};

template <int Dim>
class PpeSourceTerm {
 public:
  virtual ~PpeSourceTerm() = default;
  // One value per particle (resized to the particle count), in Pa/m^2 so
  // that it matches the PPE's Laplacian rows.
  virtual void evaluate(const SourceInput<Dim>& in, std::vector<double>& source) = 0;
  virtual const char* name() const = 0;
  // Whether evaluate() reads the start-of-step state.
  virtual bool needs_start_state() const { return false; }
};

template <int Dim>
std::unique_ptr<PpeSourceTerm<Dim>> make_ppe_source(const NumericsConfig& numerics, const KernelSet& kernels);

}  // namespace smps
