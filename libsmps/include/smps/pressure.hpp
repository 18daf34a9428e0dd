#pragma once
// The pressure Poisson equation: assembly of the symmetric positive definite
// system A p = b over the particles that carry an unknown pressure (fluid and
// wall particles off the free surface), and the solver interface.
//
// Row i:  sum_j a_ij (p_i - p_j) + shift p_i = b_i,  a_ij = coef * w_lap(r_ij),
// where j runs over fluid and wall neighbours; a free-surface j has p_j = 0
// (Dirichlet), so it adds to the diagonal only. A is symmetric because
// w_lap(r_ij) = w_lap(r_ji), and positive definite when each connected body
// touches at least one surface particle or shift > 0.
#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "smps/config.hpp"
#include "smps/neighbors.hpp"

namespace smps {

struct CsrMatrix {
  int rows = 0;
  std::vector<int> row_ptr, col;
  std::vector<double> val;
  // y = A x
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  bool is_symmetric(double tolerance) const;
};

struct PpeSystem {
  CsrMatrix matrix;
  Eigen::VectorXd rhs;
  Eigen::VectorXd solution;
  std::vector<int> unknown_of;             // particle -> unknown index, or -1
  std::vector<std::uint32_t> particle_of;  // unknown -> particle
};

// Assembles A and b (b from `source`, one value per particle) and sets the
// initial guess from `pressure` (warm start).
template <int Dim>
void assemble_ppe(const NeighborList<Dim>& list, const std::vector<double>& w_laplacian,
                  const std::vector<ParticleKind>& kind, const std::vector<std::uint8_t>& surface,
                  const std::vector<double>& source, const std::vector<double>& pressure, double coef,
                  double diagonal_shift, PpeSystem& system);

struct SolveStats {
  int iterations = 0;
  double residual = 0.0;  // |A x - b| / |b|
  bool converged = true;
  std::string message;
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;
  // Solves A x = b; x holds the initial guess on entry.
  virtual SolveStats solve(const CsrMatrix& a, const Eigen::VectorXd& b, Eigen::VectorXd& x) = 0;
  virtual const char* name() const = 0;
};

std::unique_ptr<PressureSolver> make_pressure_solver(LinearSolverKind kind, double tolerance, int max_iterations);

// |A x - b| / |b| (0 when b = 0 and A x = 0).
double relative_residual(const CsrMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x);

}  // namespace smps
