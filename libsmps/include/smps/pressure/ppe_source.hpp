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
  // Where `where` is set (numerics.source_density_surface_fallback: the free
  // surface cuts the source density kernel's support), the density terms read
  // n^k and n0 of the density kernel instead.
  struct DensityFallback {
    const std::vector<std::uint8_t>* where = nullptr;
    const std::vector<double>* start_density = nullptr;
    double n0 = 1.0;
  } fallback{};
};

// (n^k_i - n0) / n0 of the density terms, n0 the source density kernel's.
template <int Dim>
double start_density_error(const SourceInput<Dim>& in, std::size_t i, double n0) {
  const auto& f = in.fallback;
  if (f.where && (*f.where)[i]) return ((*f.start_density)[i] - f.n0) / f.n0;
  return ((*in.start_density)[i] - n0) / n0;
}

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
