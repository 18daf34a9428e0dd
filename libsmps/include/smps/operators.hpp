#pragma once
// Particle operators on a neighbour list: number density, the standard MPS
// gradient, the SMPS symmetric gradient, the Laplacian and the divergence.
// Each is a gather over a particle's own neighbours (race-free under OpenMP)
// and reads pair geometry and kernel values from a PairCache, computed once
// per particle configuration and shared by every operator.
#include <cstdint>
#include <vector>

#include "smps/kernel.hpp"
#include "smps/neighbors.hpp"

namespace smps {

// Pair geometry for every list entry k (pair i -> j = indices[k]) at one
// particle configuration, and the value of each kernel in use.
template <int Dim>
struct PairCache {
  std::vector<Vec<Dim>> rij;  // x_j - x_i
  std::vector<double> dist;   // |x_j - x_i|
  std::vector<double> w_density, w_laplacian, w_gradient;

  // Any kernel pointer may be null: its weights are then not computed.
  void update(const NeighborList<Dim>& list, const std::vector<Vec<Dim>>& x, const Kernel* density,
              const Kernel* laplacian, const Kernel* gradient);
};

// n_i = sum_{j != i} w_ij over all neighbours (dummies included), for every
// non-dummy particle; dummies get 0.
template <int Dim>
void number_density(const NeighborList<Dim>& list, const std::vector<double>& w, std::vector<double>& n);

// Number of neighbours closer than radius.
template <int Dim>
void neighbor_count(const NeighborList<Dim>& list, const std::vector<double>& dist, double radius,
                    std::vector<int>& count);

// SMPS volume density n_j = w(0) + sum_k w_jk (self term included, so that
// 1/n_j, the volume of j, stays bounded where j has few neighbours).
template <int Dim>
void volume_density(const NeighborList<Dim>& list, const std::vector<double>& w, double self_value,
                    std::vector<double>& n);

// What a gradient subtracts from p_j: p_i_min (min over i and its
// neighbours, keeps every pair force repulsive) or p_i (exact for linear p).
enum class GradientReference { MinimumPressure, OwnPressure };

// What multiplied each particle's gradient sum, kept so that the pressure
// force can be split by neighbour (wall forces): grad_i = M_i sum_j c_ij with
// c_ij = (p_j - p_ref_i) r_ij w_ij / n_j (symmetric form) or
// (p_j - p_ref_i) r_ij w_ij / |r_ij|^2 (MPS form, mps_form[i] = 1).
template <int Dim>
struct GradientTerms {
  std::vector<Mat<Dim>> multiplier;
  std::vector<double> p_ref;
  std::vector<std::uint8_t> mps_form;
};

// Standard MPS gradient (d/n0) sum_j (p_j - p_ref) r_ij w_ij / |r_ij|^2, over
// fluid and wall neighbours, for the particles with compute[i] != 0.
template <int Dim>
void gradient_mps(const NeighborList<Dim>& list, const PairCache<Dim>& cache, const std::vector<double>& w,
                  const std::vector<ParticleKind>& kind, const std::vector<double>& p, double n0,
                  GradientReference ref, const std::vector<std::uint8_t>& compute, std::vector<Vec<Dim>>& grad,
                  GradientTerms<Dim>* terms = nullptr);

struct SymmetricGradientOptions {
  GradientReference reference = GradientReference::MinimumPressure;
  GradientFallback fallback = GradientFallback::Scalar;
  double min_det_ratio = 0.2;  // det(L) / (trace(L)/d)^d below this falls back
  double fallback_n0 = 1.0;    // n0 of the MPS fallback's kernel
};

// SMPS gradient L_i^-1 sum_j (p_j - p_ref) r_ij w_ij / n_j with
// L_i = sum_j r_ij r_ij^T w_ij / n_j, over fluid and wall neighbours.
// fallback_w: kernel values for the MPS fallback (may alias w).
// Returns the number of particles that fell back.
template <int Dim>
std::size_t gradient_symmetric(const NeighborList<Dim>& list, const PairCache<Dim>& cache,
                               const std::vector<double>& w, const std::vector<double>& fallback_w,
                               const std::vector<ParticleKind>& kind, const std::vector<double>& p,
                               const std::vector<double>& volume_n, const SymmetricGradientOptions& options,
                               const std::vector<std::uint8_t>& compute, std::vector<Vec<Dim>>& grad,
                               GradientTerms<Dim>* terms = nullptr);

// MPS Laplacian of a vector field, coef * sum_j (u_j - u_i) w_ij with
// coef = 2d / (lambda n0), over all neighbours (walls and dummies carry their
// prescribed velocity: no slip), for fluid particles only.
template <int Dim>
void laplacian_fluid(const NeighborList<Dim>& list, const std::vector<double>& w,
                     const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double coef,
                     std::vector<Vec<Dim>>& out);

// MPS divergence (d/n0) sum_j (u_j - u_i) . r_ij w_ij / |r_ij|^2 for
// non-dummy particles.
template <int Dim>
void divergence_mps(const NeighborList<Dim>& list, const PairCache<Dim>& cache, const std::vector<double>& w,
                    const std::vector<ParticleKind>& kind, const std::vector<Vec<Dim>>& u, double n0,
                    std::vector<double>& div);

}  // namespace smps
